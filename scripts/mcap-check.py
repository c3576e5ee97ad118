#!/usr/bin/env python3
"""Reads an MCAP written by `fuzzyarm simulate --mcap` back with the Foxglove team's Python
readers (mcap, mcap-ros2-support): every message decodes, each run's joint states equal the
CSV the same run wrote (q, dq, tau at the CSV's times, to the bit), its signals equal the CSV's
e, s, tau, d and dhat, and the metadata holds the configuration.

usage: mcap-check.py RUN.mcap RUN.csv CONTROLLER
"""

import csv
import json
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory


def columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(row[key]) for row in rows] for key in rows[0]}


def main(mcap_path, csv_path, controller):
    table = columns(csv_path)
    joints = sum(1 for key in table if key.startswith("q") and key[1:].isdigit())
    samples = len(table["t"])
    fields = {
        "joint_states": {"position": "q", "velocity": "dq", "effort": "tau"},
        "signals": {"e": "e", "s": "s", "tau": "tau", "d": "d", "d_hat": "dhat"},
    }
    seen = {name: 0 for name in fields}
    with open(mcap_path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            prefix, _, kind = channel.topic.strip("/").partition("/")
            if prefix != controller:
                continue
            k = seen[kind]
            t = decoded.header.stamp.sec + decoded.header.stamp.nanosec * 1e-9
            assert abs(t - table["t"][k]) < 1e-9, (channel.topic, k, t, table["t"][k])
            assert message.log_time == round(table["t"][k] * 1e9), (channel.topic, k)
            assert len(decoded.name) == joints, decoded.name
            for field, column in fields[kind].items():
                got = list(getattr(decoded, field))
                want = [table[f"{column}{j + 1}"][k] for j in range(joints)]
                same = all(a == b or (a != a and b != b) for a, b in zip(got, want))
                assert same and len(got) == joints, (channel.topic, k, field, got, want)
            seen[kind] += 1
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
    assert seen == {name: samples for name in fields}, (seen, samples)
    configuration = json.loads(metadata["configuration"]["json"])
    assert "plant" in configuration and "control" in configuration
    print(f"{mcap_path}: {controller}: {samples} joint states and {samples} signals decode and equal {csv_path}; the configuration is its metadata")


if __name__ == "__main__":
    main(*sys.argv[1:])

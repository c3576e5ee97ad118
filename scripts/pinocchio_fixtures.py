#!/usr/bin/env python3
"""Writes tests/fixtures/pinocchio_<preset>.json: M, C, C q' + G, G, RNEA and ABA computed by
Pinocchio on the arm of a shipped preset, at seeded random states;
tests/fixtures/pinocchio_urdf_<robot>.json, the same on the shipped URDF robots
(assets/robots/), the Panda with its fingers locked; and
tests/fixtures/pinocchio_points_<robot>.json: points on those robots' links, their world
positions and position Jacobians.

    pip install pin numpy
    python3 scripts/pinocchio_fixtures.py

The arm is built exactly as fuzzyarm builds it: revolute joints about z, link i along its x axis,
the next joint at x = length, the centre of mass at x = com, gravity along -y.
"""
import json
import pathlib

import numpy as np
import pinocchio as pin

ROOT = pathlib.Path(__file__).resolve().parent.parent
PRESETS = ["paper-nominal", "three-link"]
STATES = 25


def build(arm):
    model = pin.Model()
    parent = 0
    placement = pin.SE3.Identity()
    for i, link in enumerate(arm["links"]):
        joint = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{i + 1}")
        inertia = pin.Inertia(
            link["mass"],
            np.array([link["com"], 0.0, 0.0]),
            np.diag([link["inertia"]] * 3),
        )
        model.appendBodyToJoint(joint, inertia, pin.SE3.Identity())
        parent = joint
        placement = pin.SE3(np.eye(3), np.array([link["length"], 0.0, 0.0]))
    model.gravity.linear = np.array([0.0, -arm["gravity"], 0.0])
    return model


def random_states(model, rng, count, low, high, speed):
    """`count` states with q uniform in [low, high], q' in [-speed, speed], q'' in [-5, 5] and tau in
    [-20, 20], drawn in that order, each with what Pinocchio computes there."""
    data = model.createData()
    n = model.nv
    states = []
    for _ in range(count):
        q = rng.uniform(low, high, n)
        dq = rng.uniform(-speed, speed, n)
        ddq = rng.uniform(-5.0, 5.0, n)
        tau = rng.uniform(-20.0, 20.0, n)
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        states.append({
            "q": q.tolist(),
            "dq": dq.tolist(),
            "ddq": ddq.tolist(),
            "tau": tau.tolist(),
            "M": mass.tolist(),
            "C": pin.computeCoriolisMatrix(model, data, q, dq).tolist(),
            "nle": pin.nonLinearEffects(model, data, q, dq).tolist(),
            "G": pin.computeGeneralizedGravity(model, data, q).tolist(),
            "rnea": pin.rnea(model, data, q, dq, ddq).tolist(),
            "aba": pin.aba(model, data, q, dq, tau).tolist(),
        })
    return states


def main():
    rng = np.random.default_rng(20201215)
    for name in PRESETS:
        preset = json.loads((ROOT / "assets" / "presets" / f"{name}.json").read_text())
        arm = preset["arm"]
        model = build(arm)
        n = model.nv
        states = random_states(model, rng, STATES, -np.pi, np.pi, 3.0)
        out = ROOT / "crates" / "fuzzyarm-core" / "tests" / "fixtures" / f"pinocchio_{name}.json"
        out.write_text(json.dumps({
            "preset": name,
            "generator": f"scripts/pinocchio_fixtures.py, pinocchio {pin.__version__}",
            "arm": arm,
            "states": states,
        }, indent=1) + "\n")
        print(f"wrote {out.relative_to(ROOT)} ({STATES} states, {n} joints)")


# Robot file, joints locked (name: value), states.
ROBOTS = [
    ("ur5_robot.urdf", {}, 100),
    ("panda.urdf", {"panda_finger_joint1": 0.02, "panda_finger_joint2": 0.02}, 100),
]


def urdf_fixtures():
    rng = np.random.default_rng(20261215)
    for file, locked, count in ROBOTS:
        path = ROOT / "assets" / "robots" / file
        model = reduced(file, locked)
        n = model.nv
        low = np.maximum(model.lowerPositionLimit, -np.pi)
        high = np.minimum(model.upperPositionLimit, np.pi)
        states = random_states(model, rng, count, low, high, 2.0)
        stem = path.stem.replace("_robot", "")
        out = ROOT / "crates" / "fuzzyarm-core" / "tests" / "fixtures" / f"pinocchio_urdf_{stem}.json"
        out.write_text(json.dumps({
            "urdf": file,
            "locked_joints": locked,
            "joints": [model.names[i] for i in range(1, model.njoints)],
            "gravity": model.gravity.linear.tolist(),
            "generator": f"scripts/pinocchio_fixtures.py, pinocchio {pin.__version__}",
            "states": states,
        }, indent=1) + "\n")
        print(f"wrote {out.relative_to(ROOT)} ({count} states, {n} joints)")


def reduced(file, locked):
    """The robot of `file` with the `locked` joints held at their values."""
    full = pin.buildModelFromUrdf(str(ROOT / "assets" / "robots" / file))
    reference = pin.neutral(full)
    lock_ids = []
    for name, value in locked.items():
        joint = full.getJointId(name)
        lock_ids.append(joint)
        reference[full.joints[joint].idx_q] = value
    return pin.buildReducedModel(full, lock_ids, reference) if lock_ids else full


def point_fixtures():
    """At random states, two random links each (every link a URDF names, fixed ones too) and a
    random point in each link's frame: the point's world position and its position Jacobian,
    J = J_v - [r]x J_w with r the point's offset from the frame's origin in the world's axes."""
    rng = np.random.default_rng(20261224)
    for file, locked, count in ROBOTS:
        model = reduced(file, locked)
        data = model.createData()
        links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
        low = np.maximum(model.lowerPositionLimit, -np.pi)
        high = np.minimum(model.upperPositionLimit, np.pi)
        points = []
        for _ in range(count):
            q = rng.uniform(low, high, model.nv)
            pin.computeJointJacobians(model, data, q)
            pin.updateFramePlacements(model, data)
            for link in rng.choice(links, 2, replace=False):
                point = rng.uniform(-0.1, 0.1, 3)
                frame = model.getFrameId(str(link))
                placement = data.oMf[frame]
                offset = placement.rotation @ point
                frame_jacobian = pin.getFrameJacobian(model, data, frame, pin.LOCAL_WORLD_ALIGNED)
                linear, angular = frame_jacobian[:3], frame_jacobian[3:]
                cross = np.array([
                    [0.0, -offset[2], offset[1]],
                    [offset[2], 0.0, -offset[0]],
                    [-offset[1], offset[0], 0.0],
                ])
                points.append({
                    "q": q.tolist(),
                    "link": str(link),
                    "point": point.tolist(),
                    "position": (placement.translation + offset).tolist(),
                    "J": (linear - cross @ angular).tolist(),
                })
        stem = pathlib.Path(file).stem.replace("_robot", "")
        out = ROOT / "crates" / "fuzzyarm-core" / "tests" / "fixtures" / f"pinocchio_points_{stem}.json"
        out.write_text(json.dumps({
            "urdf": file,
            "locked_joints": locked,
            "generator": f"scripts/pinocchio_fixtures.py, pinocchio {pin.__version__}",
            "points": points,
        }, indent=1) + "\n")
        print(f"wrote {out.relative_to(ROOT)} ({len(points)} points)")


if __name__ == "__main__":
    import sys

    if sys.argv[1:] == ["points"]:
        point_fixtures()
    else:
        main()
        urdf_fixtures()
        point_fixtures()

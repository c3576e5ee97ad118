#!/usr/bin/env bash
# A run written as MCAP read back by Python's mcap and mcap-ros2-support (installed into a
# virtual environment under target/ when missing): scripts/mcap-check.py compares it with the
# same run's CSV. usage: bash scripts/mcap-check.sh path/to/fuzzyarm
set -euo pipefail
fuzzyarm="$1"
venv=target/python-mcap
if ! "$venv/bin/python" -c "import mcap, mcap_ros2" 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet "mcap==1.6.0" "mcap-ros2-support==0.6.0"
fi
out=target/mcap-check
mkdir -p "$out"
"$fuzzyarm" simulate --preset ur5 --controller proposed --set simulation.horizon=2 \
  --mcap "$out/ur5.mcap" --csv "$out/ur5.csv" > /dev/null
"$venv/bin/python" scripts/mcap-check.py "$out/ur5.mcap" "$out/ur5.csv" proposed
# compare's runs: each under its own topics, here SMC's beside the others.
"$fuzzyarm" compare --preset paper-friction --set simulation.horizon=1 --mcap "$out/paper.mcap" > /dev/null
"$fuzzyarm" simulate --preset paper-friction --controller smc --set simulation.horizon=1 \
  --csv "$out/paper-smc.csv" > /dev/null
"$venv/bin/python" scripts/mcap-check.py "$out/paper.mcap" "$out/paper-smc.csv" smc

#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The paper's Table 4 with the shear cell twin: the R² of every bundled shear test (data/shear, the
# first repeat) against the twin run with the paper's parameter set for its material and stress
# (data/params, Tables 2 and 3) at the test's own loads (sim shear --match). Beside it the R² of the
# second repeat against the first: what a perfect model could reach.
#
#   tools/bench/shear_table4.sh [BUILD_DIR] [WORK_DIR] [THREADS]
#
# About 80 s per test on two cores; prints one row per material and stress, then the pre-shear
# overshoot of each twin run (shear_overshoot.py). Nothing is asserted.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
work="${2:-$(mktemp -d /tmp/powdertwin-table4-XXXXXX)}"
threads="${3:-$(nproc)}"
mkdir -p "$work"
export OMP_WAIT_POLICY=passive
bin="$build/bin/powdertwin"

printf '%-12s %6s %9s %9s %9s %9s %8s %8s\n' material kPa R2_twin R2_repeat tau_pre tau_twin rms_Pa wall_s
for case in old:3 old:4 old:5 new:3 new:4 new:5 new:8 new:10; do
  material="${case%%:*}" kpa="${case##*:}"
  params="$root/data/params/nmc622-${material}_$(printf '%03d' "$kpa")kPa.json"
  measured="$root/data/shear/nmc622-${material}_$(printf '%02d' "$kpa")kPa_r1.txt"
  repeat="$root/data/shear/nmc622-${material}_$(printf '%02d' "$kpa")kPa_r2.txt"
  [[ -f "$params" && -f "$measured" ]] || continue
  out="$work/${material}_${kpa}kPa"
  "$bin" sim shear --params "$params" --match "$measured" --threads "$threads" --quiet --json \
    --export "$out.txt" > "$out.json" 2> "$out.log"
  "$bin" shear compare "$measured" "$repeat" --json > "$out.repeat.json" 2>> "$out.log"
  python3 - "$material" "$kpa" "$out.json" "$out.repeat.json" << 'PY'
import json, sys
run = json.load(open(sys.argv[3]))
rep = json.load(open(sys.argv[4]))
c = run["comparison"]
pre = [p for p in c["phases"] if p["phase"] == "preshear"]
tm = sum(p["tau_measured_pa"] for p in pre) / len(pre)
ts = sum(p["tau_simulated_pa"] for p in pre) / len(pre)
print("%-12s %6s %9.3f %9.3f %9.0f %9.0f %8.0f %8.1f" % (
    "NMC-622 " + sys.argv[1], sys.argv[2], c["r2"], rep["r2"], tm, ts, c["rms_difference_pa"], run["wall_seconds"]))
PY
done
python3 "$root/tools/bench/shear_overshoot.py" "$work"/*kPa.txt
echo "runs, exports and comparisons in $work"

#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# Calibration on LIGGGHTS-made drum footage (data/drum, made by tools/recipes/drum/make_loop_data.sh
# with the values in data/drum/README.md): how many simulations it takes to recover them.
#
#   tools/bench/calibration_recovery.sh [BUILD_DIR] [WORK_DIR]
#
# 1. One parameter: rolling friction of lab-a (made with mu_r 0.2, epsd2) from its 98 rpm video,
#    budget 12 simulations.
# 2. Two parameters: rolling friction and air drag alpha_CG of lab-a (made with mu_r 0.2 and no
#    drag) from its three videos, budget 40 simulations.
# Prints for each: simulations run, wall time, the calibrated values with their 95 % intervals,
# and whether the truth lies inside. Nothing is asserted.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
work="${2:-$(mktemp -d /tmp/powdertwin-recovery-XXXXXX)}"
mkdir -p "$work"
cd "$work"
export OMP_WAIT_POLICY=passive
bin="$build/bin/powdertwin"
data="$root/data/drum"

cat > one.json << JSON
{"drum": {"videos": [{"file": "$data/lab-a_98rpm.mp4", "rpm": 98}], "spin_up_s": 1.0, "record_s": 1.6},
 "free": {"rolling_friction": [0.0, 0.5]}, "budget": 12}
JSON
cat > two.json << JSON
{"drum": {"videos": [{"file": "$data/lab-a_44rpm.mp4", "rpm": 44}, {"file": "$data/lab-a_98rpm.mp4", "rpm": 98},
                     {"file": "$data/lab-a_132rpm.mp4", "rpm": 132}], "spin_up_s": 1.0, "record_s": 1.6},
 "free": {"rolling_friction": [0.0, 0.5], "drag_alpha": [0, 300]}, "budget": 40}
JSON

report() {  # label, truth as name=value pairs, the calibrate JSON on stdin
  python3 -c '
import json, sys
r = json.load(sys.stdin)
truth = dict(kv.split("=") for kv in sys.argv[2:])
print("%s: %d simulations in %.0f s, objective %.3g" % (sys.argv[1], r["simulations"], r["wall_seconds"], r["objective"]["value"]))
for name, u in r["uncertainty"].items():
    t = float(truth.get(name, "nan"))
    inside = u["low"] <= t <= u["high"]
    print("  %-18s %.4g [%.4g, %.4g]  truth %g  %s" % (name, u["value"], u["low"], u["high"], t, "inside" if inside else "OUTSIDE"))
' "$@"
}

"$bin" calibrate one.json --out one --json --quiet 2> one.err | report "one parameter (lab-a, 98 rpm)" rolling_friction=0.2
"$bin" calibrate two.json --out two --json --quiet 2> two.err | report "two parameters (lab-a, 3 speeds)" rolling_friction=0.2 drag_alpha=0

#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The paper's Table 4 with the shear cell twin, under each reading of the tables' friction columns:
# the twin run with the paper's parameter set for a material and stress (data/params, Tables 2 and
# 3) at the loads of the bundled test of that stress (sim shear --match data/shear/..._r1.txt), the
# R² of the whole curve against it beside the paper's own, the R² of the second repeat against the
# first (what a perfect model could reach), τpre and the locus slope of test and twin, and the
# spheres' overlaps. Rows without a bundled test (aged 50 and 150 kPa) run at the set's own
# pre-shear stress with shears at 0.2-0.8 of it: no R², but τpre, slope and the overlaps.
#
#   tools/bench/shear_table4.sh [BUILD_DIR] [WORK_DIR] [THREADS]
#
# env: READINGS   the readings to run (default "sliding rolling-epsd2 rolling-cdt"): sliding =
#                 static and dynamic sliding friction (NAME.json); rolling-epsd2 / rolling-cdt =
#                 sliding = the static column, rolling friction = the dynamic column
#                 (NAME_rolling-epsd2.json, NAME_rolling-cdt.json)
#      ROWS       the rows (default "old:3 old:4 old:5 old:50 old:150 new:3 new:4 new:5 new:8 new:10")
# Runs found in WORK_DIR are reused. About 2-4 minutes per run on two cores; prints one row per
# reading, material and stress, then the pre-shear overshoot of each twin run (shear_overshoot.py).
# Nothing is asserted.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
work="${2:-$(mktemp -d /tmp/powdertwin-table4-XXXXXX)}"
threads="${3:-$(nproc)}"
readings="${READINGS:-sliding rolling-epsd2 rolling-cdt}"
rows="${ROWS:-old:3 old:4 old:5 old:50 old:150 new:3 new:4 new:5 new:8 new:10}"
mkdir -p "$work"
export OMP_WAIT_POLICY=passive
bin="$build/bin/powdertwin"
echo "$(date -u +%Y-%m-%dT%H:%MZ), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown), load $(cut -d' ' -f1-3 /proc/loadavg); runs in $work"

printf '%-14s %-8s %5s %8s %8s %9s %8s %8s %8s %8s %7s %7s %7s\n' reading material kPa R2_twin R2_paper R2_repeat \
  tau_pre tau_twin slope slope_tw ovl_mean ovl_max wall_s
for reading in $readings; do
  suffix=""
  [ "$reading" = sliding ] || suffix="_$reading"
  for case in $rows; do
    material="${case%%:*}" kpa="${case##*:}"
    params="$root/data/params/nmc622-${material}_$(printf '%03d' "$kpa")kPa${suffix}.json"
    measured="$root/data/shear/nmc622-${material}_$(printf '%02d' "$kpa")kPa_r1.txt"
    repeat="$root/data/shear/nmc622-${material}_$(printf '%02d' "$kpa")kPa_r2.txt"
    [ -f "$params" ] || { echo "no $params" >&2; continue; }
    out="$work/${reading}_${material}_${kpa}kPa"
    if [ ! -s "$out.json" ]; then
      if [ -f "$measured" ]; then
        "$bin" sim shear --params "$params" --match "$measured" --threads "$threads" --quiet --json \
          --export "$out.txt" > "$out.json.part" 2> "$out.log"
      else
        "$bin" sim shear --params "$params" --sigma-pre "$((kpa * 1000))" --fractions 0.2,0.4,0.6,0.8 \
          --threads "$threads" --quiet --json --export "$out.txt" > "$out.json.part" 2> "$out.log"
      fi
      mv "$out.json.part" "$out.json"
    fi
    rep="$out.repeat.json" meas="$out.measured.json"
    if [ -f "$measured" ]; then
      [ -s "$rep" ] || "$bin" shear compare "$measured" "$repeat" --json > "$rep" 2>> "$out.log"
      [ -s "$meas" ] || "$bin" shear analyze --json "$measured" > "$meas" 2>> "$out.log"
    else
      rep="" meas=""
    fi
    python3 - "$reading" "$material" "$kpa" "$out.json" "$rep" "$meas" << 'PY'
import json, sys
reading, material, kpa, run_file, rep_file, meas_file = sys.argv[1:7]
# The paper's Table 4 (R² between its experiments and simulations).
paper = {("old", 3): 0.90, ("old", 4): 0.83, ("old", 5): 0.85, ("old", 50): 0.91, ("old", 150): 0.85,
         ("new", 3): 0.60, ("new", 4): 0.60, ("new", 5): 0.69, ("new", 8): 0.77, ("new", 10): 0.70}
run = json.load(open(run_file))
def fmt(v, f):
    return "-" if v is None else f % v
c = run.get("comparison") or {}
loci = run.get("loci") or []
tau_twin = slope_twin = None
if loci:
    tau_twin = loci[0]["tau_pre"]
    slope_twin = loci[0]["friction"]["static_locus_slope"]
tau_meas = slope_meas = r2_rep = None
if meas_file:
    m = json.load(open(meas_file))["loci"][0]
    tau_meas, slope_meas = m["tau_pre"], m["friction"]["static_locus_slope"]
    r2_rep = json.load(open(rep_file))["r2"]
ov = run.get("overlaps") or {}
mean = ov.get("mean_fraction_of_d")
largest = ov.get("largest_fraction_of_d")
print("%-14s %-8s %5s %8s %8s %9s %8s %8s %8s %8s %7s %7s %7s" % (
    reading, "NMC " + material, kpa, fmt(c.get("r2"), "%.2f"), fmt(paper.get((material, int(kpa))), "%.2f"),
    fmt(r2_rep, "%.3f"), fmt(tau_meas, "%.0f"), fmt(tau_twin, "%.0f"), fmt(slope_meas, "%.3f"),
    fmt(slope_twin, "%.3f"), fmt(None if mean is None else 100 * mean, "%.1f%%"),
    fmt(None if largest is None else 100 * largest, "%.1f%%"), fmt(run.get("wall_seconds"), "%.0f")))
PY
  done
done
python3 "$root/tools/bench/shear_overshoot.py" "$work"/*kPa.txt
echo "runs, exports and comparisons in $work"

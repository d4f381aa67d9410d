#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The ring shear cell in LIGGGHTS 3.8: meshes, the deck, and its record as a ring-shear export.
#
# usage: tools/bench/shear_cell/shear_cell_liggghts.sh [options] OUT_DIR
#   --particles N      spheres (4148: the 12 mm bed of the specification)
#   --fractions LIST   shear fractions of sigma_pre, comma separated (0.4,0.6,0.8)
#   --sigma-pre PA     pre-shear normal stress (4000)
#   --omega RAD_S      trough speed (0.5)
#   --t-pre1 S, --t-pre S, --t-shear S
#                      first and later pre-shears, shears to failure (1.5, 1.0, 0.6)
#   --procs N          run under mpirun -np N (1: plain liggghts)
#   --var NAME=VALUE   any other variable of shear_cell_liggghts.in (repeatable)
# Writes into OUT_DIR: shear_trough.stl, shear_lid.stl, log.liggghts, screen.txt, shear_raw.txt (the deck's
# record), shear_export.txt (the export, 0.01 s rows) and summary.json (steady pre-shears,
# peaks, the line through the peaks, steps/s).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
particles=4148 fractions=0.4,0.6,0.8 sigma=4000 omega=0.5 tpre1=1.5 tpre=1.0 tshear=0.6 procs=1
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --particles) particles="$2"; shift 2 ;;
    --fractions) fractions="$2"; shift 2 ;;
    --sigma-pre) sigma="$2"; shift 2 ;;
    --omega) omega="$2"; shift 2 ;;
    --t-pre1) tpre1="$2"; shift 2 ;;
    --t-pre) tpre="$2"; shift 2 ;;
    --t-shear) tshear="$2"; shift 2 ;;
    --procs) procs="$2"; shift 2 ;;
    --var) extra+=(-var "${2%%=*}" "${2#*=}"); shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    -*) echo "unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -eq 1 ] || { echo "usage: $0 [options] OUT_DIR (see --help)" >&2; exit 2; }
command -v liggghts > /dev/null || { echo "liggghts is not installed (Debian package liggghts)" >&2; exit 2; }
out="$1"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
python3 "$here/shear_meshes.py" "$out"
read -r -a fracs <<< "${fractions//,/ }"
run=(liggghts)
if [ "$procs" -gt 1 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  run=(mpirun -np "$procs" liggghts)
fi
echo "$(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "LIGGGHTS in $out: $particles spheres, sigma_pre $sigma Pa, fractions ${fracs[*]}, omega $omega rad/s, $procs process(es)"
start=$(date +%s)
(cd "$out" && "${run[@]}" -in "$here/shear_cell_liggghts.in" -log log.liggghts -screen screen.txt \
  -var meshdir "$out" -var rawfile shear_raw.txt -var np "$particles" -var sigma_pre "$sigma" \
  -var omega "$omega" -var t_pre1 "$tpre1" -var t_pre "$tpre" -var t_shear "$tshear" \
  -var frac "${fracs[@]}" "${extra[@]}")
wall=$(( $(date +%s) - start ))
# steps/s over every run of the deck (loop times only, setup excluded)
rate=$(awk '/^Loop time of/ {t += $4; n += $9} END {if (t > 0) printf "%.0f %d %.1f", n / t, n, t}' "$out/log.liggghts")
echo "LIGGGHTS done in ${wall} s wall; steps/s, steps, loop time [s]: $rate"
python3 "$here/liggghts_to_rst.py" "$out/shear_raw.txt" "$out/shear_export.txt" --sigma-pre "$sigma" \
  --sample "LIGGGHTS 3.8 reference bed, $particles spheres of 2 mm" \
  --meta "Source=LIGGGHTS 3.8, tools/bench/shear_cell/shear_cell_liggghts.in" \
  --meta "Trough speed (rad/s)=$omega" --meta "Shear fractions=${fracs[*]}" \
  --summary "$out/summary.json"
python3 - "$out/summary.json" $rate "$procs" <<'EOF'
import json, sys
path = sys.argv[1]
s = json.load(open(path))
s["liggghts"] = {"steps_per_s": float(sys.argv[2]), "steps": int(sys.argv[3]), "loop_time_s": float(sys.argv[4]),
                 "processes": int(sys.argv[5])}
json.dump(s, open(path, "w"), indent=1)
EOF

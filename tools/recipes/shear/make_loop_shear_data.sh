#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Makes the closed-loop ring-shear series of data/drum/ (lab-g, lab-h): LIGGGHTS 3.8 runs of the
# ring shear cell of tools/bench/shear_cell (4,148 spheres of 2 mm, the plain model's materials:
# friction 0.6 between particles and 0.3 on the walls)
# at pre-shear 2 and 4 kPa, shears to failure at 0.4, 0.6 and 0.8 of it, each set with its own
# physics (data/drum/README.md, the last section) and pouring seed, written as ring-shear exports
# in the English tab dialect that `powdertwin shear analyze` reads.
#
# usage: tools/recipes/shear/make_loop_shear_data.sh [WORK_DIR]
#   WORK_DIR  scratch folder for the runs (default: a folder under /tmp); runs whose export
#             already exists there are reused
# Runs two LIGGGHTS processes at a time; about 20 minutes on two free cores.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
work=${1:-${TMPDIR:-/tmp}/powdertwin-loop-shear}
mkdir -p "$work"
cell="$repo/tools/bench/shear_cell/shear_cell_liggghts.sh"
run() { # name sigma_pre seed extra-vars...
  name=$1 sigma=$2 seed=$3
  shift 3
  if [ ! -s "$work/$name/shear_export.txt" ]; then
    "$cell" --sigma-pre "$sigma" --var seed="$seed" "$@" "$work/$name" > "$work/$name.out" 2>&1
  fi
}
set_g() { run "lab-g_$1kPa" "${1}000" 67867967 --var wmu=0.3; }
set_h() { run "lab-h_$1kPa" "${1}000" 86028121 --var wmu=0.3 --var rf_pp=0.2; }
set_g 2 & set_g 4; wait
set_h 2 & set_h 4; wait
for name in lab-g_2kPa lab-g_4kPa lab-h_2kPa lab-h_4kPa; do
  cp "$work/$name/shear_export.txt" "$repo/data/drum/$name.txt"
done

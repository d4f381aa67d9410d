#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Makes the closed-loop drum footage of data/drum/ (lab-a, lab-b, lab-c at 44, 98 and 132 rpm):
# LIGGGHTS runs of the 27 mm drum, each set with its own physics (data/drum/README.md, the
# section on how the sets were made), rendered like lab footage by render_lab_footage, a renderer
# of its own (shaded spheres, vignetting, a mount ring, noise, blur; not the twin's camera).
#
# usage: tools/recipes/drum/make_loop_data.sh BIN_DIR [WORK_DIR] [SEED]
#   BIN_DIR   the build's bin folder holding render_lab_footage
#   WORK_DIR  scratch folder for meshes and dumps (default: BIN_DIR/../drum-loop-runs); dumps that
#             already exist there are reused
#   SEED      pouring seed, a prime above 10000 (15485863); another seed writes the set
#             lab-X-sSEED_*.mp4 beside the first
# Runs two LIGGGHTS processes at a time; about 40 minutes on two cores.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
bin=${1:?usage: make_loop_data.sh BIN_DIR [WORK_DIR] [SEED]}
work=${2:-$bin/../drum-loop-runs}
seed=${3:-15485863}
mkdir -p "$work"
cd "$work"
python3 "$here/drum_meshes.py" 0.012 .
cp "$here/drum.lig" ./drum.lig

suffix=""
[ "$seed" = 15485863 ] || suffix="-s$seed"
# 1.0 s of spin-up, then 1.6 s recorded at 25 frames/s (41 frames).
run() { # name rpm extra-vars...
  name=$1 rpm=$2
  shift 2
  if [ ! -s "$name.dump" ]; then
    liggghts -in drum.lig -log "$name.log" -var rpm "$rpm" -var seed "$seed" "$@" \
      -var nspin 50000 -var nrec 80000 -var nout 2000 -var out "$name.dump.part" > "$name.screen"
    mv "$name.dump.part" "$name.dump"
  fi
}
set_a() { run "lab-a$suffix"_"$1"rpm "$1" -var rmu 0.2; }
set_b() { run "lab-b$suffix"_"$1"rpm "$1" -var drag 1 -var alpha 200; }
set_c() { run "lab-c$suffix"_"$1"rpm "$1"; }
set_a 44 & set_b 44; wait
set_c 44 & set_a 98; wait
set_b 98 & set_c 98; wait
set_a 132 & set_b 132; wait
set_c 132

mkdir -p "$repo/data/drum"
for f in lab-*"$suffix"_*rpm.dump; do
  name=${f%.dump}
  rpm=${name##*_}
  rpm=${rpm%rpm}
  "$bin/render_lab_footage" --dump "$f" --out "$repo/data/drum/$name.mp4" --seed "$rpm"
done

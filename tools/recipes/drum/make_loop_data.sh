#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Makes the closed-loop drum footage of data/drum/ (lab-a ... lab-f at 44, 98 and 132 rpm):
# LIGGGHTS runs of the 27 mm drum, each set with its own physics (data/drum/README.md, the
# section on how the sets were made), rendered like lab footage by render_lab_footage, a renderer
# of its own (shaded spheres, vignetting, a mount ring, noise, blur; not the twin's camera).
#
# usage: tools/recipes/drum/make_loop_data.sh BIN_DIR [WORK_DIR] [SEED]
#   BIN_DIR   the build's bin folder holding render_lab_footage
#   WORK_DIR  scratch folder for meshes and dumps (default: BIN_DIR/../drum-loop-runs); dumps that
#             already exist there are reused
#   SEED      pouring seed of the sets a, b and c, a prime above 10000 (15485863); another seed
#             writes the set lab-X-sSEED_*.mp4 beside the first. The sets d, e and f are poured
#             with seeds of their own (below), whatever SEED says.
#   env SETS  the sets to make (default "a b c")
# Runs two LIGGGHTS processes at a time; about 40 minutes on two cores per three sets.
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
run() { # name rpm seed extra-vars...
  name=$1 rpm=$2 s=$3
  shift 3
  if [ ! -s "$name.dump" ]; then
    liggghts -in drum.lig -log "$name.log" -var rpm "$rpm" -var seed "$s" "$@" \
      -var nspin 50000 -var nrec 80000 -var nout 2000 -var out "$name.dump.part" > "$name.screen"
    mv "$name.dump.part" "$name.dump"
  fi
}
set_a() { run "lab-a$suffix"_"$1"rpm "$1" "$seed" -var rmu 0.2; }
set_b() { run "lab-b$suffix"_"$1"rpm "$1" "$seed" -var drag 1 -var alpha 200; }
set_c() { run "lab-c$suffix"_"$1"rpm "$1" "$seed"; }
set_d() { run lab-d_"$1"rpm "$1" 104395301 -var drag 1 -var alpha 200 -var rmu 0.15; }
set_e() { run lab-e_"$1"rpm "$1" 122949823 -var fill 0.55; }
set_f() { run lab-f_"$1"rpm "$1" 141650939 -var psd 1; }
# two runs at a time
jobs=""
for set in ${SETS:-a b c}; do
  for rpm in 44 98 132; do jobs="$jobs $set:$rpm"; done
done
pending=0
for job in $jobs; do
  "set_${job%%:*}" "${job##*:}" &
  pending=$((pending + 1))
  if [ $pending -eq 2 ]; then wait; pending=0; fi
done
wait

mkdir -p "$repo/data/drum"
for set in ${SETS:-a b c}; do
  case $set in a|b|c) sfx=$suffix ;; *) sfx="" ;; esac
  for f in lab-"$set$sfx"_*rpm.dump; do
  name=${f%.dump}
  rpm=${name##*_}
  rpm=${rpm%rpm}
  "$bin/render_lab_footage" --dump "$f" --out "$repo/data/drum/$name.mp4" --seed "$rpm"
  done
done

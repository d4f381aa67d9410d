#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Makes the bundled drum footage in data/drum/: runs LIGGGHTS on the 27 mm drum for the
# "experiment" (plain model plus cohesion and air drag) and the plain model at 44, 98 and 132 rpm,
# then renders each dump through the virtual camera (make_drum_videos) to H.264 mp4: the
# experiment through the lab camera, the plain model through both the ideal and the lab camera
# (sim_*, sim-lab_*), so that exp_* against sim-lab_* differ by physics alone.
#
# usage: tools/recipes/drum/make_drum_data.sh BIN_DIR [WORK_DIR]
#   BIN_DIR   the build's bin folder holding make_drum_videos
#   WORK_DIR  scratch folder for meshes and dumps (default: BIN_DIR/../drum-runs); dumps that
#             already exist there are reused.
# Takes about 15 minutes on one core. The truth of each file is in data/drum/README.md.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
bin=${1:?usage: make_drum_data.sh BIN_DIR [WORK_DIR]}
work=${2:-$bin/../drum-runs}
mkdir -p "$work"
cd "$work"
python3 "$here/drum_meshes.py" 0.012 .
cp "$here/drum.lig" ./drum.lig

# experiment: cohesion 15 kJ/m3 (simplified JKR) and quadratic drag alpha_CG = 90
COH=15000
ALPHA=90
run() { # name rpm coh alpha
  if [ ! -s "$1.dump" ]; then
    liggghts -in drum.lig -log "$1.log" -var rpm "$2" -var coh "$3" -var alpha "$4" \
      -var nspin 40000 -var nrec 100000 -var nout 2000 -var out "$1.dump.part" > "$1.screen"
    mv "$1.dump.part" "$1.dump"
  fi
}
for rpm in 44 98 132; do
  run "exp_${rpm}rpm" "$rpm" "$COH" "$ALPHA"
  run "sim_${rpm}rpm" "$rpm" 0 0
done

mkdir -p "$repo/data/drum"
for rpm in 44 98 132; do  # camera noise seed = rpm
  "$bin/make_drum_videos" --dump "exp_${rpm}rpm.dump" --out "$repo/data/drum/exp_${rpm}rpm.mp4" --lab --seed "$rpm"
  "$bin/make_drum_videos" --dump "sim_${rpm}rpm.dump" --out "$repo/data/drum/sim_${rpm}rpm.mp4" --seed "$rpm"
  "$bin/make_drum_videos" --dump "sim_${rpm}rpm.dump" --out "$repo/data/drum/sim-lab_${rpm}rpm.mp4" --lab --seed "$rpm"
done

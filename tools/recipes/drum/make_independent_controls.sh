#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Makes the independently drawn controls of data/drum/ (lab-i, lab-j at 44, 98 and 132 rpm): the
# plain-model LIGGGHTS runs of the closed-loop sets (the runs of lab-c, make_loop_data.sh: same
# deck, seed and lengths), drawn by render_drum_dump.py, a renderer in Python and NumPy written
# apart from the twin's camera and from render_lab_footage, in two looks of its own
# (data/drum/README.md).
#
# usage: tools/recipes/drum/make_independent_controls.sh [WORK_DIR]
#   WORK_DIR  scratch folder for meshes and dumps (default: build/drum-loop-runs, the folder
#             make_loop_data.sh uses); dumps that already exist there are reused
#   PYTHON    the Python with NumPy and OpenCV (Debian: python3-numpy, python3-opencv); python3
# Two LIGGGHTS processes at a time (about 5 minutes each on a free core), then six renderings
# (about a minute each).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
work=${1:-$repo/build/drum-loop-runs}
py=${PYTHON:-python3}
mkdir -p "$work"
cd "$work"
[ -s shell.stl ] || python3 "$here/drum_meshes.py" 0.012 .
cp "$here/drum.lig" ./drum.lig
run() { # name rpm
  if [ ! -s "$1.dump" ]; then
    liggghts -in drum.lig -log "$1.log" -var rpm "$2" -var seed 15485863 \
      -var nspin 50000 -var nrec 80000 -var nout 2000 -var out "$1.dump.part" > "$1.screen"
    mv "$1.dump.part" "$1.dump"
  fi
}
run lab-c_44rpm 44 & run lab-c_98rpm 98; wait
run lab-c_132rpm 132

render="$py $here/render_drum_dump.py"
for rpm in 44 98 132; do
  # lab-i: a dark bed on a back-lit drum; glossy spheres, vignetting, a thin dark rim
  $render "lab-c_${rpm}rpm.dump" "$repo/data/drum/lab-i_${rpm}rpm.mp4" --seed "$rpm" \
    --width 432 --height 408 --cx 213.4 --cy 199.2 --radius-px 171 \
    --rim-px 4 --rim-level 25 --outside-level 60 --empty-level 200 --powder-level 70 \
    --shading glossy --light vignette --light-strength 0.18 --blur 1.3 --noise 4.5
  # lab-j: a light bed on a dark drum; matte spheres, a light gradient, a darker thin rim
  $render "lab-c_${rpm}rpm.dump" "$repo/data/drum/lab-j_${rpm}rpm.mp4" --seed "$((rpm + 1))" \
    --width 400 --height 400 --cx 198.0 --cy 203.5 --radius-px 166 \
    --rim-px 4 --rim-level 20 --outside-level 60 --empty-level 60 --powder-level 200 \
    --shading lambert --light gradient --light-strength 0.25 --light-direction 30 --blur 1.2 --noise 4
done

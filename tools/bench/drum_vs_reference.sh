#!/bin/bash
# Times the embedded DEM core against LIGGGHTS 3.8 (1 and 2 MPI ranks) and LAMMPS
# (1 and 2 ranks) on the same rotating drum, started from the same settled bed, and prints
# particle-steps per second and the ratios.
#
# usage: tools/bench/drum_vs_reference.sh [BUILD_DIR] [LENGTH=0.12] [STEPS=5000]
# env:   WORK=folder for logs (default a fresh temporary folder), SKIP_REFERENCE=1 to time
#        only PowderTwin.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../../build}" && pwd)"
length="${2:-0.12}"
steps="${3:-5000}"
pt="$build/bin/powdertwin"
[ -x "$pt" ] || { echo "no powdertwin binary at $pt (build it first)" >&2; exit 2; }
work="${WORK:-$(mktemp -d -t powdertwin-drum-bench.XXXXXX)}"
mkdir -p "$work"
cd "$work"
omega=$(python3 -c "import math; print(44*2*math.pi/60)")
echo "drum L = $length m, $steps rotating steps at 44 rpm; logs in $work"

json_field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }

"$pt" bench drum --length "$length" --steps "$steps" --threads 1 --json --write-data drum.data > pt1.json
"$pt" bench drum --length "$length" --steps "$steps" --threads 2 --json > pt2.json
n=$(json_field pt1.json particles)
pt1=$(json_field pt1.json particle_steps_per_s)
pt2=$(json_field pt2.json particle_steps_per_s)

loop_rate() {  # particle-steps/s from a LAMMPS/LIGGGHTS log
  python3 - "$1" "$n" "$steps" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.findall(r"Loop time of ([0-9.eE+-]+) on", text)
print(float(sys.argv[2]) * float(sys.argv[3]) / float(m[-1]) if m else "nan")
PY
}

lig1=nan; lig2=nan; lmp1=nan; lmp2=nan
if [ "${SKIP_REFERENCE:-0}" != "1" ]; then
  python3 "$here/drum_meshes.py" "$length" . > meshes.txt
  mpi="mpirun --allow-run-as-root"
  for np in 1 2; do
    $mpi -np $np liggghts -in "$here/drum_liggghts.in" -var datafile drum.data -var L "$length" \
        -var omega "$omega" -var nsteps "$steps" -log "liggghts.np$np.log" > "liggghts.np$np.out" 2>&1
    $mpi -np $np lmp -in "$here/drum_lammps.in" -var datafile drum.data -var L "$length" \
        -var omega "$omega" -var nsteps "$steps" -log "lammps.np$np.log" > "lammps.np$np.out" 2>&1
  done
  lig1=$(loop_rate liggghts.np1.log); lig2=$(loop_rate liggghts.np2.log)
  lmp1=$(loop_rate lammps.np1.log); lmp2=$(loop_rate lammps.np2.log)
fi

python3 - "$n" "$steps" "$pt1" "$pt2" "$lig1" "$lig2" "$lmp1" "$lmp2" <<'PY'
import math, sys
n, steps = int(sys.argv[1]), int(sys.argv[2])
pt1, pt2, lig1, lig2, lmp1, lmp2 = (float(x) for x in sys.argv[3:])
print(f"particles {n}, steps {steps}")
print(f"{'engine':<22}{'1 core':>14}{'2 cores':>14}{'speed-up':>10}")
for name, a, b in (("PowderTwin (OpenMP)", pt1, pt2), ("LIGGGHTS 3.8 (MPI)", lig1, lig2), ("LAMMPS (MPI)", lmp1, lmp2)):
    print(f"{name:<22}{a:>14.4g}{b:>14.4g}{b / a if a == a and b == b else float('nan'):>10.2f}")
for name, a, b in (("LIGGGHTS", lig1, lig2), ("LAMMPS", lmp1, lmp2)):
    if not math.isnan(a):
        print(f"PowderTwin / {name}: {pt1 / a:.2f}x on 1 core, {pt2 / b:.2f}x on 2 cores")
PY

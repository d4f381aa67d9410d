#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# Times the embedded DEM core against LIGGGHTS 3.8 (1 and 2 MPI ranks) and LAMMPS
# (1 and 2 ranks) on the same rotating drum, started from the same settled bed, and prints
# particle-steps per second and the ratios.
#
# usage: tools/bench/drum_vs_reference.sh [BUILD_DIR] [LENGTH=0.12] [STEPS=5000]
# env:   WORK=folder for logs (default a fresh temporary folder), SKIP_REFERENCE=1 to time
#        only PowderTwin, REPEATS=N to run every engine N times (alternating) and report the
#        median and every run (default 1; this machine's speed drifts by 10-40 % between
#        minutes, so the 2-core/1-core ratio of runs made next to each other is printed too).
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

repeats="${REPEATS:-1}"
# The bed is settled once; the first run keeps it as a checkpoint for every later run.
"$pt" bench drum --length "$length" --steps 1 --threads 1 --json --write-data drum.data --settled settled.ptchk > /dev/null
# With two threads, the OpenMP threads wait spinning, as the reference engines' MPI ranks do
# (the CLI's default, passive waiting, is for machines shared with other jobs). Not with one:
# OpenMP's idle spare thread would then spin on the other core, which slows the measured one
# here by about 20 % (the two virtual cores seem to share a physical one).
for r in $(seq "$repeats"); do
  "$pt" bench drum --length "$length" --steps "$steps" --threads 1 --json --settled settled.ptchk > "pt1.$r.json"
  OMP_WAIT_POLICY=active "$pt" bench drum --length "$length" --steps "$steps" --threads 2 --json \
      --settled settled.ptchk > "pt2.$r.json"
done
n=$(json_field pt1.1.json particles)
pt1=$(for r in $(seq "$repeats"); do json_field "pt1.$r.json" particle_steps_per_s; done)
pt2=$(for r in $(seq "$repeats"); do json_field "pt2.$r.json" particle_steps_per_s; done)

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
  for r in $(seq "$repeats"); do
    for np in 1 2; do
      $mpi -np $np liggghts -in "$here/drum_liggghts.in" -var datafile drum.data -var L "$length" \
          -var omega "$omega" -var nsteps "$steps" -log "liggghts.np$np.$r.log" > "liggghts.np$np.$r.out" 2>&1
      $mpi -np $np lmp -in "$here/drum_lammps.in" -var datafile drum.data -var L "$length" \
          -var omega "$omega" -var nsteps "$steps" -log "lammps.np$np.$r.log" > "lammps.np$np.$r.out" 2>&1
    done
  done
  rates() { for r in $(seq "$repeats"); do loop_rate "$1.$r.log"; done; }
  lig1=$(rates liggghts.np1); lig2=$(rates liggghts.np2)
  lmp1=$(rates lammps.np1); lmp2=$(rates lammps.np2)
fi

# Each list holds one rate per repeat, in run order. The speed-up is the median of the
# ratios of runs made next to each other (the machine's speed drifts between minutes, so
# this is steadier than a ratio of medians); both are printed.
python3 - "$n" "$steps" "$repeats" "$pt1" "$pt2" "$lig1" "$lig2" "$lmp1" "$lmp2" <<'PY'
import math, statistics, sys
n, steps, repeats = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
runs = [[float(x) for x in arg.split()] for arg in sys.argv[4:10]]
med = [statistics.median(r) for r in runs]
pt1, pt2, lig1, lig2, lmp1, lmp2 = med
def paired(a, b):
    return statistics.median(y / x for x, y in zip(a, b))
print(f"particles {n}, steps {steps}, median of {repeats} run(s) per engine")
print(f"{'engine':<22}{'1 core':>14}{'2 cores':>14}{'speed-up':>10}{'paired':>9}")
for name, k in (("PowderTwin (OpenMP)", 0), ("LIGGGHTS 3.8 (MPI)", 2), ("LAMMPS (MPI)", 4)):
    a, b = med[k], med[k + 1]
    print(f"{name:<22}{a:>14.4g}{b:>14.4g}{b / a:>10.2f}{paired(runs[k], runs[k + 1]):>9.2f}")
for name, a, b in (("LIGGGHTS", lig1, lig2), ("LAMMPS", lmp1, lmp2)):
    if not math.isnan(a):
        print(f"PowderTwin / {name}: {pt1 / a:.2f}x on 1 core, {pt2 / b:.2f}x on 2 cores")
if repeats > 1:
    print("runs (particle-steps/s, in order):")
    for name, k in (("PowderTwin", 0), ("LIGGGHTS", 2), ("LAMMPS", 4)):
        if not math.isnan(med[k]):
            print(f"  {name:<11} 1: " + " ".join(f"{x:.3g}" for x in runs[k]) + "   2: " + " ".join(f"{x:.3g}" for x in runs[k + 1]))
PY

#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The backends side by side on one drum condition, and the cost of the SLURM path per candidate.
#
#   tools/bench/engine_backends.sh [BUILD_DIR] [WORK_DIR]
#
# 1. The plain model's drum (R 27 mm, L 12 mm, 1,968 spheres) at 44 rpm, 0.25 s settling, 0.5 s
#    spin-up, 1.5 s recorded, dt 3.125e-5 s (72,000 steps): `powdertwin sim drum` on the
#    embedded twin (1 thread), and on the LIGGGHTS and LAMMPS backends with 1 and 2 MPI ranks
#    (the exported deck, run in a run folder, read back through the same camera). Prints wall
#    time, particle-steps per second and the centroid each measured.
# 2. The SLURM path's overhead per candidate: a short embedded run (0.1 s + 0.2 s) four times
#    here and four times as a job on a single-node SLURM started on this machine
#    (tools/slurm/local_cluster.sh); the difference of the means is the overhead.
# Nothing is asserted; the figures go to docs/scale-out.md.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
work="${2:-$(mktemp -d /tmp/powdertwin-backends-XXXXXX)}"
bin="$build/bin/powdertwin"
mkdir -p "$work"
cd "$work"
export OMP_WAIT_POLICY=passive
condition=(--rpm 44 --spin-up 0.5 --seconds 1.5 --quiet --json --run-dir "$work/runs")

row() {  # label, then the JSON of sim drum on stdin
  python3 -c '
import json, sys
r = json.load(sys.stdin)
a = r["analysis"]["centroid_r"]
rate = r["particles"] * r["steps"] / r["wall_seconds"]
print("%-22s %8.1f s %12.3g %10.4f %8.4f" % (sys.argv[1], r["wall_seconds"], rate, a[0], a[1]))' "$1"
}

echo "drum, 44 rpm, 1968 spheres, 72,000 steps"
printf '%-22s %10s %12s %10s %8s\n' backend wall particle-steps/s x/R y/R
"$bin" sim drum "${condition[@]}" | row "embedded (1 thread)"
for engine in liggghts lammps; do
  for ranks in 1 2; do
    "$bin" sim drum "${condition[@]}" --backend "$engine" --ranks "$ranks" | row "$engine ($ranks rank$([ "$ranks" = 1 ] || echo s))"
  done
done

echo
echo "SLURM path, overhead per candidate (embedded, 0.1 s + 0.2 s, 4 runs each)"
cluster="$work/cluster"
if ! out="$("$root/tools/slurm/local_cluster.sh" start "$cluster" 2>&1)"; then
  echo "skipped: the local SLURM cluster did not start: $out"
  exit 0
fi
eval "$out"
trap '"$root/tools/slurm/local_cluster.sh" stop "$cluster"' EXIT
short=(--rpm 44 --spin-up 0.1 --seconds 0.2 --quiet --json --run-dir "$work/runs")
mean() { python3 -c 'import sys; v=[float(x) for x in sys.argv[1:]]; print("%.2f" % (sum(v)/len(v)))' "$@"; }
here=() slurm=()
for _ in 1 2 3 4; do
  here+=("$("$bin" sim drum "${short[@]}" | python3 -c 'import json,sys; print(json.load(sys.stdin)["wall_seconds"])')")
  slurm+=("$("$bin" sim drum "${short[@]}" --scheduler slurm | python3 -c 'import json,sys; print(json.load(sys.stdin)["wall_seconds"])')")
done
h="$(mean "${here[@]}")" s="$(mean "${slurm[@]}")"
echo "here: mean $h s (${here[*]})"
echo "SLURM job: mean $s s (${slurm[*]})"
python3 -c "print('overhead per candidate: %.2f s' % ($s - $h))"

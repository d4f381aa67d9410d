#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# How the cost of a particle-step grows with the bed: the reference drum (R 27 mm, d 2 mm, 50 %
# fill, 44 rpm) at five lengths, about 2k, 10k, 20k, 40k and 80k spheres, on one core, each
# settled once (kept as a checkpoint in WORK) and timed from its settled bed. Prints
# particle-steps per second (wall and CPU) and each rate relative to the 2k bed's.
#
# usage: tools/bench/drum_cost_growth.sh [BUILD_DIR] [PARTICLE_STEPS=4e7]
# env:   WORK=folder for the beds and logs (default a fresh temporary folder; give one to reuse the
#        settled beds), REPEATS=N runs per bed, alternating between the beds (default 1).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../../build}" && pwd)"
budget="${2:-4e7}"
pt="$build/bin/powdertwin"
[ -x "$pt" ] || { echo "no powdertwin binary at $pt (build it first)" >&2; exit 2; }
work="${WORK:-$(mktemp -d -t powdertwin-cost-growth.XXXXXX)}"
mkdir -p "$work"
cd "$work"
repeats="${REPEATS:-1}"
lengths="0.012 0.06 0.12 0.24 0.48"
echo "reference drum at lengths $lengths m, 1 thread, about $budget particle-steps each; logs in $work"
echo "load: $(uptime | sed 's/.*load average: //')"
for L in $lengths; do
  [ -f "bed.$L.ptchk" ] || "$pt" bench drum --length "$L" --steps 1 --threads 1 --json --settled "bed.$L.ptchk" > /dev/null
done
for r in $(seq "$repeats"); do
  for L in $lengths; do
    n=$(python3 -c "import json; print(json.load(open('/dev/stdin'))['particles'])" \
        < <("$pt" bench drum --length "$L" --steps 1 --threads 1 --json --settled "bed.$L.ptchk"))
    steps=$(python3 -c "print(max(200, int(float('$budget') / $n)))")
    "$pt" bench drum --length "$L" --steps "$steps" --threads 1 --json --settled "bed.$L.ptchk" > "run.$L.$r.json"
  done
done
python3 - "$repeats" $lengths <<'PY'
import json, statistics, sys
repeats, lengths = int(sys.argv[1]), sys.argv[2:]
rows = []
for L in lengths:
    runs = [json.load(open(f"run.{L}.{r}.json")) for r in range(1, repeats + 1)]
    wall = statistics.median(j["particle_steps_per_s"] for j in runs)
    cpu = statistics.median(j["particles"] * j["steps"] / j["cpu_seconds"] for j in runs)
    rows.append((L, runs[0]["particles"], runs[0]["steps"], wall, cpu, runs[0]["bytes_per_particle"]))
print(f"{'length m':>9}{'spheres':>9}{'steps':>7}{'wall ps/s':>12}{'cpu ps/s':>12}{'vs 2k (cpu)':>13}{'B/particle':>12}")
for L, n, s, wall, cpu, b in rows:
    print(f"{L:>9}{n:>9}{s:>7}{wall:>12.4g}{cpu:>12.4g}{cpu / rows[0][4]:>13.2f}{b:>12.0f}")
spread = max(r[4] for r in rows) / min(r[4] for r in rows) - 1
print(f"largest / smallest CPU rate: +{100 * spread:.0f} %")
PY

#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# Times the embedded DEM core against LIGGGHTS 3.8 on the GranuDrum bed: 29,000 spheres of
# 1.05-1.50 mm with the size distribution of data/granudrum/granudrum.sim, CDT rolling friction on
# every contact, the drum turning at 45 rpm, dt 1e-5 s. PowderTwin settles the bed once
# (bench_granudrum, tools/bench/GranuDrumBed.h) and writes it as a data file; LIGGGHTS runs the
# instrument's own deck (granudrum.sim with its meshes as shipped) from that bed: the deck's
# insertion is replaced by reading the bed, its first run by STEPS steps, and what follows it
# (the recorded run and its dump) is left out; every other command is the deck's. Prints
# particle-steps per second on 1 and 2 cores, the ratios, and where LIGGGHTS' time goes.
#
# usage: tools/bench/granudrum_vs_liggghts.sh [BUILD_DIR] [STEPS=2000]
# env:   WORK=folder for logs (default a fresh temporary folder), REPEATS=N runs of every engine,
#        alternating (default 1), SKIP_REFERENCE=1 to time PowderTwin only.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
steps="${2:-2000}"
bench="$build/bin/bench_granudrum"
[ -x "$bench" ] || { echo "no bench_granudrum at $bench (build it first)" >&2; exit 2; }
work="${WORK:-$(mktemp -d -t powdertwin-granudrum-bench.XXXXXX)}"
mkdir -p "$work"
cd "$work"
repeats="${REPEATS:-1}"
echo "GranuDrum bed, $steps rotating steps at 45 rpm; logs in $work; load: $(uptime | sed 's/.*load average: //')"

json_field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }

"$bench" --steps 1 --json --settled settled.ptchk --write-data granudrum.data > /dev/null

# The instrument's deck with the bed read instead of inserted.
python3 - "$root/data/granudrum/granudrum.sim" granudrum_bench.sim <<'PY'
import sys
src, out = sys.argv[1], sys.argv[2]
commands, pending = [], ""
for raw in open(src):
    line = raw.split("#", 1)[0].rstrip()
    if line.endswith("&"):
        pending += line[:-1] + " "
        continue
    commands.append((pending + line).strip())
    pending = ""
insertion = ("particletemplate/sphere", "particledistribution/", "insert/stream")
lines = []
for c in commands:
    words = c.split()
    if not words:
        continue
    if words[0] == "create_box":
        lines.append("read_data ${datafile}")
    elif words[0] == "fix" and any(w.startswith(insertion) for w in words[3:4]):
        continue
    elif words[0] == "run":
        lines.append("run ${nsteps}")
        break  # the recorded run and its dump are not timed
    else:
        lines.append(c)
open(out, "w").write("# granudrum.sim (data/granudrum/, GPL-3.0) with the bed read from a data file\n"
                     + "\n".join(lines) + "\n")
PY
ln -sfn "$root/data/granudrum/mesh" mesh

for r in $(seq "$repeats"); do
  "$bench" --steps "$steps" --threads 1 --json --settled settled.ptchk > "pt1.$r.json"
  OMP_WAIT_POLICY=active "$bench" --steps "$steps" --threads 2 --json --settled settled.ptchk > "pt2.$r.json"
  if [ "${SKIP_REFERENCE:-0}" != "1" ]; then
    for np in 1 2; do
      mpirun --allow-run-as-root -np $np liggghts -in granudrum_bench.sim -var datafile granudrum.data \
          -var nsteps "$steps" -log "liggghts.np$np.$r.log" > "liggghts.np$np.$r.out" 2>&1
    done
  fi
done

python3 - "$steps" "$repeats" "${SKIP_REFERENCE:-0}" <<'PY'
import json, re, statistics, sys
steps, repeats, skip = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3] == "1"
pt = {t: [json.load(open(f"pt{t}.{r}.json")) for r in range(1, repeats + 1)] for t in (1, 2)}
n = pt[1][0]["particles"]
def loop(log):
    text = open(log).read()
    m = re.findall(r"Loop time of ([0-9.eE+-]+) on", text)
    atoms = re.findall(r"^\s*%d\s+(\d+)\s" % steps, text, re.M)
    return (n * steps / float(m[-1]) if m else float("nan")), text
rate = {("PowderTwin", t): [j["particle_steps_per_s"] for j in pt[t]] for t in (1, 2)}
logs = {}
if not skip:
    for np in (1, 2):
        runs = [loop(f"liggghts.np{np}.{r}.log") for r in range(1, repeats + 1)]
        rate[("LIGGGHTS", np)] = [x for x, _ in runs]
        logs[np] = runs[-1][1]
print(f"particles {int(n)}, steps {steps}, median of {repeats} run(s) per engine; "
      f"PowderTwin {pt[1][0]['bytes_per_particle']:.0f} bytes per particle on 1 thread")
print(f"{'engine':<22}{'1 core':>14}{'2 cores':>14}{'speed-up':>10}{'paired':>9}")
for name in ("PowderTwin", "LIGGGHTS"):
    if (name, 1) not in rate:
        continue
    a, b = rate[(name, 1)], rate[(name, 2)]
    paired = statistics.median(y / x for x, y in zip(a, b))
    print(f"{name:<22}{statistics.median(a):>14.4g}{statistics.median(b):>14.4g}"
          f"{statistics.median(b) / statistics.median(a):>10.2f}{paired:>9.2f}")
if not skip:
    for t in (1, 2):
        print(f"PowderTwin / LIGGGHTS on {t} core(s): "
              f"{statistics.median(rate[('PowderTwin', t)]) / statistics.median(rate[('LIGGGHTS', t)]):.2f}x")
    # LIGGGHTS' own account of its time (1 rank): the MPI task timing breakdown.
    block = re.search(r"MPI task timing breakdown:\n(.*?)\n\n", logs[1], re.S)
    if block:
        print("LIGGGHTS 1 rank, where the time goes:")
        for row in block.group(1).splitlines():
            print("  " + row)
    lost = re.findall(r"^\s*%d\s+(\d+)\s" % steps, logs[1], re.M)
    if lost:
        print(f"LIGGGHTS atoms at the end: {lost[-1]} of {int(n)}")
PY

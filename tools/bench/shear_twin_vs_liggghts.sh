#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The ring shear cell twin against LIGGGHTS 3.8 (tools/bench/shear_cell): the default cell
# (ri 16 mm, ro 32 mm, 16 + 16 bars, 4,148 spheres of 2 mm), mu 0.6 particle-particle, 0.5
# particle-wall, e 0.5, pre-shear at 4 kPa and shears at 0.4, 0.6 and 0.8 of it, each code on
# SEEDS random beds (a single bed's locus slope scatters by about +-0.07). Both series go through
# the same evaluation (powdertwin shear analyze). Prints per run the steady pre-shear stress, the
# points and the locus slope, then the means over seeds, their differences and the speeds (one
# yield locus of the twin's default protocol: wall seconds on the two cores).
#
# usage: tools/bench/shear_twin_vs_liggghts.sh [BUILD_DIR]
# env:   SEEDS=3, WORK=folder for the runs (default a fresh temporary folder; runs found there
#        are reused), THREADS=2 (the twin's), PARTICLES=4148 (both codes' bed),
#        ROLLING=0 (rolling friction on every pair and wall, e.g. 0.3), ROLLING_MODEL=epsd2 (or cdt)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../../build}" && pwd)"
bin="$build/bin/powdertwin"
[ -x "$bin" ] || { echo "no powdertwin at $bin (build it first)" >&2; exit 2; }
command -v liggghts > /dev/null || { echo "liggghts is not installed" >&2; exit 2; }
work="${WORK:-$(mktemp -d -t powdertwin-shear-vs-liggghts.XXXXXX)}"
seeds="${SEEDS:-3}"
mkdir -p "$work"
echo "$(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "commit $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown); runs in $work"
# LIGGGHTS pour seeds (primes) and the twin's placement seeds.
lseeds=(49979693 67867967 86028121 104395301 122949823)
tseeds=(32452843 11 12 13 14)
material=(--static-friction 0.6 --dynamic-friction 0.6 --wall-friction 0.5 --restitution 0.5)
particles="${PARTICLES:-4148}" rolling="${ROLLING:-0}" model="${ROLLING_MODEL:-epsd2}"
deckvars=(--particles "$particles")
if [ "$rolling" != 0 ]; then
  # The twin's flags set the particle-particle coefficient; the walls' comes from a parameter set.
  cat > "$work/rolling.json" <<JSON
{"format": "powdertwin-parameter-set", "version": 1, "name": "cross-check: rolling friction $rolling ($model) on every pair",
 "contacts": {"particle_particle": {"restitution": 0.5, "static_friction": 0.6, "dynamic_friction": 0.6, "rolling_friction": $rolling, "rolling_model": "$model"},
              "particle_wall": {"restitution": 0.5, "static_friction": 0.5, "dynamic_friction": 0.5, "rolling_friction": $rolling, "rolling_model": "$model"}}}
JSON
  material=(--params "$work/rolling.json")
  deckvars+=(--var "rf_pp=$rolling" --var "rf_pw=$rolling")
  [ "$model" = cdt ] && deckvars+=(--var rolling_cdt=1)
fi
if [ "$rolling" = 0 ]; then echo "bed of $particles spheres, no rolling resistance"; else echo "bed of $particles spheres, rolling friction $rolling ($model) on every pair and wall"; fi
for ((k = 0; k < seeds; ++k)); do
  t="$work/twin_$k"
  if [ ! -s "$t.json" ]; then
    "$bin" sim shear "${material[@]}" --particles "$particles" --sigma-pre 4000 --fractions 0.4,0.6,0.8 --threads "${THREADS:-2}" \
      --seed "${tseeds[$k]}" --export "$t.txt" --json --quiet > "$t.json.part"
    mv "$t.json.part" "$t.json"
  fi
  l="$work/liggghts_$k"
  if [ ! -s "$l/shear_export.txt" ]; then
    "$here/shear_cell/shear_cell_liggghts.sh" "${deckvars[@]}" --var "seed=${lseeds[$k]}" "$l" > "$l.log" 2>&1
  fi
  "$bin" shear analyze --json "$l/shear_export.txt" > "$l.analysis.json" 2> /dev/null || true
done
python3 - "$work" "$seeds" <<'PY'
import json, statistics, sys, re
work, seeds = sys.argv[1], int(sys.argv[2])
def locus(j):
    l = j["loci"][0]
    return ([p[1] for p in l["preshear_points"]], l["points"], l["friction"]["static_locus_slope"], l["tau_c"])
rows = {"twin": [], "liggghts": []}
for k in range(seeds):
    t = json.load(open(f"{work}/twin_{k}.json"))
    rows["twin"].append(locus(t) + (t["wall_seconds"], t["steps"]))
    a = json.load(open(f"{work}/liggghts_{k}.analysis.json"))
    log = open(f"{work}/liggghts_{k}.log").read()
    m = re.search(r"steps/s, steps, loop time \[s\]: (\S+) (\S+) (\S+)", log)
    rows["liggghts"].append(locus(a) + ((float(m.group(3)), int(m.group(2))) if m else (float("nan"), 0)))
for code, rs in rows.items():
    for k, (pre, pts, slope, tc, wall, steps) in enumerate(rs):
        bad = [p for p, f in zip(pts, (0.4, 0.6, 0.8)) if abs(p[0] - f * 4000) > 0.1 * f * 4000]
        print(f"{code:9s} bed {k}: tau_pre {statistics.mean(pre):6.0f} Pa, points " +
              ", ".join(f"({s:.0f}, {t:.0f})" for s, t in pts) + f", slope {slope:.3f}, tau_c {tc:5.0f} Pa, "
              f"{steps} steps in {wall:.0f} s ({steps / wall:.0f} steps/s)" + ("  [a shear off its load: " + str(bad) + "]" if bad else ""))
def offLoad(pts):
    return any(abs(p[0] - f * 4000) > 0.1 * f * 4000 for p, f in zip(pts, (0.4, 0.6, 0.8)))
def summary(code, valid=False):
    rs = [r for r in rows[code] if not (valid and offLoad(r[1]))]
    pre = statistics.mean(statistics.mean(r[0]) for r in rs)
    slopes = [r[2] for r in rs]
    return pre, statistics.mean(slopes), (statistics.stdev(slopes) if len(slopes) > 1 else float("nan"))
tp, ts, tsd = summary("twin")
lp, ls, lsd = summary("liggghts")
print(f"mean over {seeds} beds: tau_pre twin {tp:.0f} Pa, LIGGGHTS {lp:.0f} Pa ({100 * (tp - lp) / lp:+.1f} %, target within 10 %)")
print(f"               slope   twin {ts:.3f} (sd {tsd:.3f}), LIGGGHTS {ls:.3f} (sd {lsd:.3f}); difference {ts - ls:+.3f} (target within 0.06)")
vp, vs, vsd = summary("liggghts", True)
tvp, tvs, tvsd = summary("twin", True)
if (vs, tvs) != (ls, ts):
    print(f"  beds with every shear at its load only: slope twin {tvs:.3f}, LIGGGHTS {vs:.3f}; difference {tvs - vs:+.3f}")
tw = statistics.mean(r[4] for r in rows["twin"]); lw = statistics.mean(r[4] for r in rows["liggghts"])
print(f"speed: twin {tw:.0f} s per locus (three points) on the two cores; LIGGGHTS {lw:.0f} s on one core")
PY

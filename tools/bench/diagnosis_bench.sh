#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The diagnosis on the bundled LIGGGHTS-made drum sets at full length (data/drum/lab-*.json:
# 1.0 s spin-up, 1.6 s recorded, three speeds each): per set the effect named, the fitted
# parameter with its interval, the error before and after, the simulations and the wall time.
#
# usage: tools/bench/diagnosis_bench.sh [BUILD_DIR]   env: SETS="a b c", WORK=folder, PARALLEL=2
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
work="${WORK:-$(mktemp -d -t powdertwin-diagnosis.XXXXXX)}"
echo "$(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "commit $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown); results in $work"
for set in ${SETS:-a b c}; do
  "$build/bin/powdertwin" diagnose "$root/data/drum/lab-$set.json" --out "$work/lab-$set" --parallel "${PARALLEL:-2}" \
    --quiet --json > "$work/lab-$set.json"
  python3 - "$work/lab-$set.json" "$set" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
chosen = d["chosen"]["parameters"] if d["chosen"] else {}
fit = "; ".join(f"{k} {v['value']:.4g} [{v['low']:.4g}, {v['high']:.4g}]" for k, v in chosen.items()) or "-"
print(f"lab-{sys.argv[2]}: effect {d['effect']:18s} {fit:40s} error {d['error_before']:.2f} -> {d['error_after']:.2f} % of R, "
      f"{d['simulations']} simulations in {d['wall_seconds']:.0f} s")
PY
done

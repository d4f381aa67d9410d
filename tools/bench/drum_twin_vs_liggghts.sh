#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The drum twin against LIGGGHTS 3.8 at full length: the plain model (R 27 mm, L 12 mm, 1,968
# spheres of 2 mm, dt 2e-5 s) at 44, 98 and 132 rpm, with CDT rolling resistance (mu_r 0.3,
# 44 rpm) and with air drag (alpha_CG 90, eqs. 21-22, air at rest, 98 rpm); 1.5 s spin-up and
# 2 s recorded at 25 fps. Both codes turn the bed LIGGGHTS settled; the twin also settles and
# turns its own. Every run goes through the twin's camera and the drum analysis. Prints both
# codes' time-averaged centroid (% of R) and dynamic angle per case, and their differences.
#
# usage: tools/bench/drum_twin_vs_liggghts.sh [BUILD_DIR] [extra options of drum_twin_vs_liggghts]
#        e.g. --spin-up 0.4 --record 0.6 (the tests' lengths), --cases 44rpm,98rpm, --no-own-bed,
#        --dt 3.125e-5 (the twin's default time step on both sides)
# env:   WORK=folder for the runs (default a fresh temporary folder), WORKERS=N cases side by
#        side (default 2: one per core; every engine runs on one thread)
# LIGGGHTS makes about 900 steps/s at 1,968 spheres on a free core (half that with the drag's
# atom-style variables), the twin about 4,500: some 20 minutes on two free cores, about an hour
# on the development machine under a load of 10-15. With --reuse a later invocation in the same
# WORK folder keeps the LIGGGHTS bed and runs and repeats only the twin.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-$here/../../build}" && pwd)"
shift $(( $# > 0 ? 1 : 0 ))
exe="$build/bin/drum_twin_vs_liggghts"
[ -x "$exe" ] || { echo "no drum_twin_vs_liggghts at $exe (build it first)" >&2; exit 2; }
command -v liggghts > /dev/null || { echo "liggghts is not installed" >&2; exit 2; }
work="${WORK:-$(mktemp -d -t powdertwin-drum-vs-liggghts.XXXXXX)}"
mkdir -p "$work"
echo "$(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "commit $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown); runs in $work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$exe" --work "$work" --workers "${WORKERS:-2}" --json "$work/figures.json" "$@"

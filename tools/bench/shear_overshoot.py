#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The pre-shear overshoot of twin exports (sim shear --export, with the phase column).

For each pre-shear: tau smoothed over 20 samples (0.2 s at the twin's 100 Hz); the overshoot is
the highest smoothed value in the first 40 % of the phase over the steady value (the mean of the
last quarter), and the late spread the range of the smoothed value over the second half, which is
what force-chain scatter alone gives. An overshoot well above the late spread is a real one.

    shear_overshoot.py EXPORT.txt...     one line per file
"""
import sys


def preshears(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("Time (s)")) + 1
    out, cur, kind = [], [], None
    for line in lines[start:]:
        cols = line.split("\t")
        if len(cols) < 5:
            continue
        phase = cols[4].strip()
        if phase != kind:
            if kind == "preshear" and cur:
                out.append(cur)
            cur, kind = [], phase
        cur.append(float(cols[2]))
    if kind == "preshear" and cur:
        out.append(cur)
    return out


def overshoot(tau, window=20):
    smooth = [sum(tau[i:i + window]) / window for i in range(len(tau) - window + 1)]
    if len(smooth) < 4:
        return None
    n = max(3, len(tau) // 4)
    steady = sum(tau[-n:]) / n
    early = smooth[: max(1, int(0.4 * len(tau)) - window // 2)]
    late = smooth[len(smooth) // 2:]
    return max(early) / steady - 1.0, (max(late) - min(late)) / steady


if __name__ == "__main__":
    for path in sys.argv[1:]:
        values = [v for v in (overshoot(p) for p in preshears(path)) if v]
        text = ", ".join("%+.1f %% (spread %.1f %%)" % (100 * o, 100 * s) for o, s in values)
        mean = sum(o for o, _ in values) / len(values) if values else float("nan")
        spread = sum(s for _, s in values) / len(values) if values else float("nan")
        print("%s: overshoot mean %+.1f %%, late spread mean %.1f %%; per pre-shear: %s" % (path, 100 * mean, 100 * spread, text))

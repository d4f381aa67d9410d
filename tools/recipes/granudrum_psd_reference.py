#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Reference numbers for the size distribution of data/granudrum/solidsizer_mcc.csv, computed
# with Python's standard library (csv, statistics, bisect) independently of the C++ code, for
# tests/libanalysis/sizer/SizeDistributionTest.cpp. Run from the project's root:
#   python3 tools/recipes/granudrum_psd_reference.py > tests/libanalysis/sizer/solidsizer_mcc_reference.json
import bisect
import csv
import itertools
import json
import statistics
import sys

SOURCE = "data/granudrum/solidsizer_mcc.csv"

with open(SOURCE, encoding="utf-8-sig", newline="") as f:
    sizes_um = [float(row["xFmax"]) for row in csv.DictReader(f)]
mm = sorted(x / 1000.0 for x in sizes_um)
n = len(mm)

# Number-based quantiles: statistics.quantiles, 'inclusive' (linear between order statistics).
deciles = statistics.quantiles(mm, n=10, method="inclusive")

# Volume-based quantiles: the cumulative volume curve, linear between neighbouring sizes.
volumes = [x ** 3 for x in mm]
cumulative = list(itertools.accumulate(volumes))
total = cumulative[-1]


def volume_quantile(p):
    target = p * total
    i = bisect.bisect_left(cumulative, target)
    if i == 0:
        return mm[0]
    below = cumulative[i - 1]
    return mm[i - 1] + (target - below) / volumes[i] * (mm[i] - mm[i - 1])


def table(edges, ends_take_outliers):
    counts = [0] * (len(edges) - 1)
    below = above = 0
    outside_volume = 0.0
    for x in mm:
        if x < edges[0] or x > edges[-1]:
            outside_volume += x ** 3
        if x < edges[0]:
            below += 1
            if ends_take_outliers:
                counts[0] += 1
        elif x > edges[-1]:
            above += 1
            if ends_take_outliers:
                counts[-1] += 1
        else:
            counts[min(bisect.bisect_right(edges, x) - 1, len(counts) - 1)] += 1
    counted = sum(counts)
    mids = [(a + b) / 2 for a, b in zip(edges, edges[1:])]
    volume = sum(c * d ** 3 for c, d in zip(counts, mids))
    return {
        "edges_mm": edges,
        "counts": counts,
        "below": below,
        "outside_volume_fraction": outside_volume / total,
        "above": above,
        "number_fraction": [c / counted for c in counts],
        "mass_fraction": [c * d ** 3 / volume for c, d in zip(counts, mids)],
    }


lo, hi = volume_quantile(0.01), volume_quantile(0.99)
ten = [lo + (hi - lo) * k / 10 for k in range(11)]
deck = [1.025 + 0.05 * k for k in range(11)]  # mid-points 1.05 .. 1.50 mm, the deck's classes

json.dump(
    {
        "source": SOURCE,
        "made_by": "tools/recipes/granudrum_psd_reference.py (Python " + sys.version.split()[0] + ", standard library)",
        "count": n,
        "min_mm": mm[0],
        "max_mm": mm[-1],
        "mean_mm": statistics.fmean(mm),
        "number_d10_mm": deciles[0],
        "number_d50_mm": deciles[4],
        "number_d90_mm": deciles[8],
        "volume_d10_mm": volume_quantile(0.1),
        "volume_d50_mm": volume_quantile(0.5),
        "volume_d90_mm": volume_quantile(0.9),
        "ten_classes": table(ten, False),
        "deck_classes": table(deck, False),
    },
    sys.stdout,
    indent=2,
)
sys.stdout.write("\n")

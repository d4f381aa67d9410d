#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The record of shear_cell_liggghts.in as a ring-shear export the project's reader reads.

Input: the deck's raw record (columns step time Fx Fy Fz Tx Ty Tz zlid phase cycle, one row
every few steps). Output: the English tab-separated dialect of libanalysis/shear
(ShearExportWriter's english-tab style with the lid height and phase columns): a metadata
block (sample, cell, pre-shear normal stress, shear area, ...), a blank line, then

    Time (s)  Normal stress (Pa)  Shear stress (Pa)  Lid height (mm)  Phase

one row per 0.01 s (the mean of the raw rows in that interval), with
sigma = F_z / A, A = pi (ro^2 - ri^2), and tau = |T_z| / (2 pi (ro^3 - ri^3) / 3), and the
phase labels preshear / shear (empty while the lid is placed, reloaded, unloaded or the
trough reversed). Time starts at the first raw row.

It also evaluates the series itself: the steady pre-shear stress (means over the last
--steady-fraction of each pre-shear), each shear's peak (the largest --peak-window running
mean of tau) and the line through the peaks (least squares, tau = slope sigma + intercept),
printed and, with --summary FILE, written as JSON.

usage: liggghts_to_rst.py RAW OUT.txt [--sigma-pre PA] [--ri M] [--ro M] [--interval S]
                          [--sample TEXT] [--date YYYY-MM-DD] [--no-phase] [--summary FILE]
"""
import argparse
import datetime
import json
import math
import sys

PHASE_LABEL = {1: "preshear", 2: "shear"}


def read_raw(path):
    header = None
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                header = line[1:].split()
                continue
            rows.append([float(v) for v in line.split()])
    if header is None:
        header = "step time Fx Fy Fz Tx Ty Tz zlid phase cycle".split()
    if not rows:
        raise SystemExit("%s: no data rows" % path)
    cols = {name: [r[i] for r in rows] for i, name in enumerate(header)}
    for need in ("time", "Fz", "Tz", "zlid", "phase"):
        if need not in cols:
            raise SystemExit("%s: no column '%s' (found %s)" % (path, need, " ".join(header)))
    return cols


def binned(cols, interval, area, arm_volume):
    """Rows of (time, sigma, tau, lid height [m], phase code, cycle) per interval."""
    t = cols["time"]
    t0 = t[0]
    out = []
    k = 0
    i = 0
    n = len(t)
    while i < n:
        k += 1
        end = k * interval + 1e-9 * interval
        members = []
        while i < n and t[i] - t0 <= end:
            members.append(i)
            i += 1
        if not members:
            continue
        m = len(members)
        fz = sum(cols["Fz"][j] for j in members) / m
        tz = sum(cols["Tz"][j] for j in members) / m
        z = sum(cols["zlid"][j] for j in members) / m
        codes = [int(round(cols["phase"][j])) for j in members]
        phase = max(set(codes), key=codes.count)
        cycle = int(round(cols["cycle"][members[-1]])) if "cycle" in cols else 0
        out.append((k * interval, fz / area, abs(tz) / arm_volume, z, phase, cycle))
    return out


def number(v, decimals):
    s = "%.*f" % (decimals, v)
    if s.startswith("-") and not any(c in "123456789" for c in s):
        s = s[1:]
    return s


def segments(rows):
    """Maximal runs of one (phase, cycle) as (phase, cycle, first index, last index)."""
    segs = []
    start = 0
    for i in range(1, len(rows) + 1):
        if i == len(rows) or (rows[i][4], rows[i][5]) != (rows[start][4], rows[start][5]):
            segs.append((rows[start][4], rows[start][5], start, i - 1))
            start = i
    return segs


def evaluate(rows, steady_fraction, peak_window, interval):
    pre, shears = [], []
    for phase, cycle, a, b in segments(rows):
        span = rows[a:b + 1]
        if phase == 1 and len(span) >= 4:
            tail = span[int(len(span) * (1 - steady_fraction)):]
            pre.append({"cycle": cycle, "start": span[0][0] - interval, "end": span[-1][0],
                        "sigma": sum(r[1] for r in tail) / len(tail),
                        "tau": sum(r[2] for r in tail) / len(tail),
                        "tau_first_half_of_tail": sum(r[2] for r in tail[:len(tail) // 2]) / max(1, len(tail) // 2),
                        "tau_second_half_of_tail": sum(r[2] for r in tail[len(tail) // 2:]) / max(1, len(tail) - len(tail) // 2)})
        elif phase == 2 and len(span) >= 4:
            w = max(1, int(round(peak_window / interval)))
            best, at = -1.0, 0
            for j in range(0, len(span) - w + 1):
                mean = sum(r[2] for r in span[j:j + w]) / w
                if mean > best:
                    best, at = mean, j
            # the shear's normal stress: mean over the span after its first tenth (the servo's
            # transient as the trough starts)
            body = span[len(span) // 10:]
            shears.append({"cycle": cycle, "start": span[0][0] - interval, "end": span[-1][0],
                           "sigma": sum(r[1] for r in body) / len(body),
                           "tau_peak": best, "time_peak": span[at + w // 2][0],
                           "sigma_at_peak": sum(r[1] for r in span[at:at + w]) / w,
                           "tau_end": sum(r[2] for r in span[-w:]) / w})
    fit = None
    if len(shears) >= 2:
        xs = [s["sigma"] for s in shears]
        ys = [s["tau_peak"] for s in shears]
        n = len(xs)
        mx, my = sum(xs) / n, sum(ys) / n
        sxx = sum((x - mx) ** 2 for x in xs)
        sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
        slope = sxy / sxx
        intercept = my - slope * mx
        resid = [y - (slope * x + intercept) for x, y in zip(xs, ys)]
        fit = {"slope": slope, "intercept_pa": intercept,
               "friction_angle_deg": math.degrees(math.atan(slope)),
               "rms_residual_pa": math.sqrt(sum(r * r for r in resid) / n)}
    return {"preshears": pre, "shears": shears, "peak_line": fit}


def main():
    p = argparse.ArgumentParser(description="The shear cell deck's record as a ring-shear export.")
    p.add_argument("raw")
    p.add_argument("out")
    p.add_argument("--sigma-pre", type=float, default=4000.0, help="pre-shear normal stress [Pa] (4000)")
    p.add_argument("--ri", type=float, default=0.016)
    p.add_argument("--ro", type=float, default=0.032)
    p.add_argument("--interval", type=float, default=0.01, help="export interval [s] (0.01)")
    p.add_argument("--sample", default="LIGGGHTS 3.8 reference bed (2 mm spheres)")
    p.add_argument("--cell", default="Schulze ring shear cell, DEM (ri 16 mm, ro 32 mm, 16 bars)")
    p.add_argument("--date", default=datetime.date.today().isoformat())
    p.add_argument("--meta", action="append", default=[], metavar="KEY=VALUE",
                   help="a further metadata line (repeatable)")
    p.add_argument("--no-phase", action="store_true", help="leave out the phase column")
    p.add_argument("--steady-fraction", type=float, default=0.3,
                   help="part of each pre-shear averaged for its steady value (0.3)")
    p.add_argument("--peak-window", type=float, default=0.05, help="running mean for a shear's peak [s] (0.05)")
    p.add_argument("--summary", help="write the evaluation as JSON here")
    a = p.parse_args()

    area = math.pi * (a.ro ** 2 - a.ri ** 2)
    arm_volume = 2 * math.pi * (a.ro ** 3 - a.ri ** 3) / 3
    cols = read_raw(a.raw)
    rows = binned(cols, a.interval, area, arm_volume)

    lines = []
    def entry(key, value):
        lines.append("%s\t%s" % (key, value))
    entry("Sample", a.sample)
    entry("Cell", a.cell)
    entry("Date", a.date)
    entry("Pre-shear normal stress (Pa)", number(a.sigma_pre, 0))
    entry("Shear area (cm²)", number(area * 1e4, 3))
    for kv in a.meta:
        key, _, value = kv.partition("=")
        entry(key.strip(), value.strip())
    lines.append("")
    header = ["Time (s)", "Normal stress (Pa)", "Shear stress (Pa)", "Lid height (mm)"]
    if not a.no_phase:
        header.append("Phase")
    lines.append("\t".join(header))
    for t, sigma, tau, z, phase, _ in rows:
        cells = [number(t, 2), number(sigma, 1), number(tau, 1), number(z * 1e3, 4)]
        if not a.no_phase:
            cells.append(PHASE_LABEL.get(phase, ""))
        lines.append("\t".join(cells))
    with open(a.out, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(lines) + "\n")

    ev = evaluate(rows, a.steady_fraction, a.peak_window, a.interval)
    ev["rows"] = len(rows)
    ev["shear_area_m2"] = area
    print("%s: %d rows every %g s (%.2f s)" % (a.out, len(rows), a.interval, rows[-1][0] if rows else 0))
    for s in ev["preshears"]:
        print("pre-shear %d (%.2f-%.2f s): sigma %.0f Pa, tau steady %.0f Pa (halves of the window %.0f / %.0f)"
              % (s["cycle"], s["start"], s["end"], s["sigma"], s["tau"], s["tau_first_half_of_tail"],
                 s["tau_second_half_of_tail"]))
    for s in ev["shears"]:
        print("shear %d (%.2f-%.2f s): sigma %.0f Pa, tau peak %.0f Pa at %.2f s, tau at the end %.0f Pa"
              % (s["cycle"], s["start"], s["end"], s["sigma"], s["tau_peak"], s["time_peak"], s["tau_end"]))
    if ev["peak_line"]:
        f = ev["peak_line"]
        print("line through the peaks: tau = %.4f sigma + %.1f Pa (phi %.1f deg, rms residual %.1f Pa)"
              % (f["slope"], f["intercept_pa"], f["friction_angle_deg"], f["rms_residual_pa"]))
    if a.summary:
        with open(a.summary, "w") as f:
            json.dump(ev, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()

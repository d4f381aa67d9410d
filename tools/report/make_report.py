#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Writes the main job's report (report.html) from what the job wrote into its folder.

usage: make_report.py OUT_DIR

Reads (each optional; a missing part is said so in the report): shear.json (shear analyze
--json of the bundled exports), start.json (params from-shear), twin_shear.json (sim shear
--json), diagnosis/diagnosis.json (diagnose), and the images the job drew (shear_*.png,
overlay_*.png). Writes OUT_DIR/report.html atomically (a temporary file, then a rename).
"""
import html
import json
import math
import os
import re
import sys


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


# Figures with the digits that mean something, by the rule of the library's formatFigure
# (libanalysis/common/Figures.h) that the CLI, the GUI and the decks' caveats use: from an
# uncertainty (shown to two significant digits, the value to the same place), else three
# significant digits; an exponent beyond 1e6 and below 1e-3. The JSON files keep every digit.
def _leading_place(x):
    p = math.floor(math.log10(x))
    if 10.0 ** (p + 1) <= x:
        p += 1
    if 10.0 ** p > x:
        p -= 1
    return p


def _round_half_away(x):
    # As C++'s std::round (Python's round() takes halves to the even neighbour).
    return math.copysign(math.floor(abs(x) + 0.5), x)


def _rounded(v, place):
    if place >= 0:
        return _round_half_away(v / 10.0 ** place) * 10.0 ** place
    return _round_half_away(v * 10.0 ** -place) / 10.0 ** -place


def _figure(v, place, trim):
    if math.isnan(v):
        return "-"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    r = _rounded(v, place)
    if r == 0:
        r = 0.0
    if r != 0 and (abs(r) >= 1e6 or abs(r) < 1e-3):
        text = f"{r:.{max(0, _leading_place(abs(r)) - place)}e}"
        mantissa, exponent = text.split("e")
        text = mantissa + "e" + exponent[0] + exponent[1:].rjust(2, "0")
    else:
        text = f"{r:.{max(0, -place)}f}"
    if trim:
        mantissa, _, exponent = text.partition("e")
        if "." in mantissa:
            mantissa = mantissa.rstrip("0").rstrip(".")
        text = mantissa + ("e" + exponent if exponent else "")
    return text


def figure(v, digits=3):
    """v to `digits` significant digits, trailing zeros dropped."""
    if v == 0 or not math.isfinite(v):
        return _figure(v, 1 - digits, True)
    return _figure(v, _leading_place(abs(v)) - digits + 1, True)


def _usable(u):
    return u is not None and math.isfinite(u) and u > 0


def with_uncertainty(v, u):
    if not _usable(u):
        return figure(v)
    place = _leading_place(u) - 1
    return f"{_figure(v, place, False)} ± {_figure(u, place, False)}"


def with_interval(v, low, high):
    half = 0.5 * abs(high - low)
    if not _usable(half):
        return f"{figure(v)} [{figure(low)}, {figure(high)}]"
    place = _leading_place(half) - 1
    return f"{_figure(v, place, False)} [{_figure(low, place, False)}, {_figure(high, place, False)}]"


def fmt(v, digits=3):
    """A value of a JSON file as the report shows it: numbers and quantities with units ("359.2668
    J/m^3", as parameter sets write them) to `digits` significant digits, anything else as text."""
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        return html.escape(figure(float(v), digits))
    m = re.fullmatch(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S.*)?", str(v))
    if m:
        number = figure(float(m.group(1)), digits)
        return html.escape(number + (" " + m.group(2) if m.group(2) else ""))
    return html.escape(str(v))


def fmt_pm(stat, scale=1.0):
    """A mean ± standard deviation of a repeats entry, to the digits of its deviation."""
    return html.escape(with_uncertainty(stat["mean"] * scale, stat["std"] * scale))


def table(header, rows):
    out = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def image(folder, name, caption):
    if not os.path.exists(os.path.join(folder, name)):
        return f"<p class='missing'>({html.escape(name)} was not made)</p>"
    return f"<figure><img src='{html.escape(name)}' alt='{html.escape(caption)}'><figcaption>{html.escape(caption)}</figcaption></figure>"


def shear_section(folder, shear):
    parts = ["<h2>1. Shear tests (RST-01 exports)</h2>"]
    if not shear:
        return parts + ["<p class='missing'>shear.json is missing.</p>"]
    rows = []
    for s in shear.get("repeats", []):
        rows.append([fmt(s["sample"]), fmt(s["nominal_sigma_pre"] / 1000, 3), fmt(s["n"]),
                     fmt_pm(s["sigma1"], 1 / 1000), fmt_pm(s["sigma_c"], 1 / 1000), fmt_pm(s["ffc"]),
                     fmt_pm(s["phi_lin_deg"]), f"{fmt_pm(s['mu_static'])} / {fmt_pm(s['mu_dynamic'])}"])
    parts.append(table(["sample", "σpre (kPa)", "repeats", "σ1 (kPa)", "σc (kPa)", "ffc", "φlin (°)", "μs / μd"], rows))
    ff = []
    for f in shear.get("flow_function", []):
        pts = ", ".join(f"({p[0] / 1000:.2f}, {p[1] / 1000:.2f})" for p in f["points"])
        ff.append([fmt(f["sample"]), pts, fmt(f["slope"]), fmt(f["intercept"])])
    parts.append("<h3>Flow function σc(σ1), kPa</h3>" + table(["sample", "points", "slope", "intercept (Pa)"], ff))
    parts.append(image(folder, "shear_measured.png", "A measured shear test: the series with its points, the yield locus with both Mohr circles"))
    return parts


def twin_shear_section(folder, start, twin):
    parts = ["<h2>2. Start parameters from the shear tests, and the shear cell twin</h2>"]
    if start:
        pp = start["contacts"]["particle_particle"]
        parts.append(table(["parameter", "value"], [["μs (particle–particle)", fmt(pp["static_friction"])],
                                                    ["μd (particle–particle)", fmt(pp["dynamic_friction"])],
                                                    ["cohesion energy density", fmt(pp["cohesion_energy_density"])]]))
    else:
        parts.append("<p class='missing'>start.json is missing.</p>")
    if twin:
        rows = [[f"{p['start']:.2f}–{p['end']:.2f}", fmt(p["tau"], 4), "yes" if p["steady"] else "NO"] for p in twin["preshears"]]
        parts.append(f"<p>The twin at σpre 4 kPa: {twin['particles']} spheres, {twin['simulated_seconds']:.2f} s simulated in "
                     f"{twin['wall_seconds']:.0f} s.</p>")
        parts.append(table(["pre-shear (s)", "τ steady (Pa)", "steady"], rows))
        for l in twin.get("loci", []):
            pts = ", ".join(f"({p[0]:.0f}, {p[1]:.0f})" for p in l["points"])
            parts.append(f"<p>Simulated points of incipient flow (σ, τ) in Pa: {pts}; locus slope "
                         f"{l['friction']['static_locus_slope']:.3f}, τc {l['tau_c']:.0f} Pa, ffc {fmt(l['ffc'])}.</p>")
        parts.append(image(folder, "shear_twin.png", "The twin's series, evaluated like the measurement"))
        c = twin.get("comparison")
        if c and c.get("r2") is not None:
            parts.append(f"<p>Against the measured test it was run for ({html.escape(os.path.basename(c['measured']))}): "
                         f"R² {c['r2']:.3f} over {c['samples']} measured samples of {len(c['phases'])} paired phases, "
                         f"rms difference {c['rms_difference_pa']:.0f} Pa (two repeats of a bundled test reach about "
                         f"0.98). The start values come from the tester's friction coefficients; the drum loop "
                         f"below calibrates the model on the drum, not on this curve.</p>")
            parts.append(image(folder, "shear_compare.png", "Experiment (grey) and the twin (black) on the measured time axis, phase by phase"))
    else:
        parts.append("<p class='missing'>twin_shear.json is missing.</p>")
    return parts


def diagnosis_section(folder, d):
    parts = ["<h2>3. Drum: diagnosis of the missing effect</h2>"]
    if not d:
        return parts + ["<p class='missing'>diagnosis/diagnosis.json is missing.</p>"]
    parts.append(f"<p class='verdict'><b>Effect: {html.escape(d['effect'])}</b> — {html.escape(d['verdict'])}</p>")
    o = d["objective"]
    parts.append(f"<p>Objective of the starting model {figure(o['start'])} over {o['observations']} observations "
                 f"(within the noise below {figure(o['noise_band'])}); {d['simulations']} simulations in {d['wall_seconds']:.0f} s.</p>")
    rows = []
    for c in [d["existing"]] + d["candidates"]:
        est = "; ".join(html.escape(f"{k} {with_interval(v['value'], v['low'], v['high'])}") for k, v in c["parameters"].items())
        rows.append([fmt(c["effect"]), fmt(c["objective"], 4), f"{100 * c['removed']:.1f} %", est])
    parts.append("<h3>Candidates</h3>" + table(["effect", "objective", "residual removed", "fitted (95 % interval)"], rows))
    rows = []
    for c in d["per_condition"]:
        b, a = c["centroid_shift_percent_r"]["before"], c["centroid_shift_percent_r"]["after"]
        rows.append([fmt(c["condition"]), f"{b[0]:.2f}", f"{a[0]:.2f}", f"{b[1]:.2f}", f"{a[1]:.2f}",
                     f"{c['angle_difference_deg']['before']:+.1f}", f"{c['angle_difference_deg']['after']:+.1f}"])
    parts.append("<h3>Centroid shift, simulated − measured (% of the drum radius), before and after</h3>")
    parts.append(table(["condition", "x before", "x after", "y before", "y after", "angle before (°)", "angle after (°)"], rows))
    parts.append(f"<p><b>Error (RMS centroid shift): {d['error_before']:.2f} % of R before, {d['error_after']:.2f} % after.</b></p>")
    for rpm in (44, 98, 132):
        parts.append(image(folder, f"overlay_before_{rpm}rpm.png", f"{rpm} rpm: experiment (light gray) and the starting model (black)"))
        parts.append(image(folder, f"overlay_after_{rpm}rpm.png", f"{rpm} rpm: experiment and the final model"))
    return parts


def parameters_section(d):
    parts = ["<h2>4. The calibrated parameter set</h2>"]
    if not d:
        return parts + ["<p class='missing'>no diagnosis, no calibrated set.</p>"]
    p = d["parameters"]["contacts"]
    rows = []
    for pair in ("particle_particle", "particle_wall", "particle_end_walls"):
        c = p[pair]
        rows.append([pair.replace("_", "–", 1).replace("_", " "), fmt(c["restitution"]), fmt(c["static_friction"]),
                     fmt(c["dynamic_friction"]), fmt(c["rolling_friction"]), fmt(c["cohesion_energy_density"])])
    parts.append(table(["pair", "e", "μs", "μd", "μr", "cohesion"], rows))
    parts.append(f"<p>Air drag α_CG {fmt(d['parameters']['air_drag']['alpha_cg'])}. Written as <code>calibrated.json</code> "
                 "(the parameter-set format of docs/parameters.md).</p>")
    return parts


def decks_section(folder):
    parts = ["<h2>5. The calibrated set as LIGGGHTS and LAMMPS decks</h2>"]
    rows = []
    for name in sorted(os.listdir(os.path.join(folder, "decks"))) if os.path.isdir(os.path.join(folder, "decks")) else []:
        if not name.endswith(".json"):
            continue
        d = load(os.path.join(folder, "decks", name))
        if not d:
            continue
        caveats = "<br>".join(html.escape(c) for c in d.get("caveats", [])) or "none"
        rows.append([f"decks/{name[:-5]}/{d['deck']}", str(d["particles"]), str(d["steps"]), caveats])
    if not rows:
        return parts + ["<p class='missing'>no decks exported.</p>"]
    parts.append(table(["deck", "particles", "steps", "what the engine does not reproduce"], rows))
    parts.append("<p>Each runs as written from inside its folder (<code>liggghts -in DECK</code>, <code>lmp -in DECK</code>, "
                 "or under <code>mpirun</code>); <code>powdertwin sim import</code> reads the runs back (docs/scale-out.md).</p>")
    return parts


def main():
    folder = sys.argv[1]
    shear = load(os.path.join(folder, "shear.json"))
    start = load(os.path.join(folder, "start.json"))
    twin = load(os.path.join(folder, "twin_shear.json"))
    diag = load(os.path.join(folder, "diagnosis", "diagnosis.json"))
    body = ["<h1>PowderTwin: the closed loop on the bundled data</h1>"]
    body += shear_section(folder, shear)
    body += twin_shear_section(folder, start, twin)
    body += diagnosis_section(folder, diag)
    body += parameters_section(diag)
    body += decks_section(folder)
    page = ("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>PowderTwin report</title><style>"
            "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
            "table{border-collapse:collapse;margin:0.8em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}"
            "th{background:#eee}td:first-child{text-align:left}img{max-width:100%}figure{margin:1em 0}"
            ".missing{color:#a00}.verdict{font-size:1.1em}</style></head><body>\n" + "\n".join(body) + "\n</body></html>\n")
    target = os.path.join(folder, "report.html")
    tmp = target + ".part"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(tmp, target)
    print(target)


if __name__ == "__main__":
    main()

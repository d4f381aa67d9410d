// SPDX-License-Identifier: Apache-2.0
// make_shear_data: writes data/shear/ — virtual RST-01 exports of aged ("old") and fresh
// ("new") NMC-622 at the paper's pre-shear normal stresses 3, 4, 5, 8, 10 kPa, three repeats
// each, in several export dialects, plus a flow-function run and typed tables of evaluated
// points. Every file's construction (the truth the evaluation must give) goes to truth.json
// and to the table in README.md. Deterministic for a given --seed.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "libanalysis/shear/FrictionCoefficients.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/shear/ShearSegmentation.h"
#include "libanalysis/shear/SyntheticShearTest.h"
#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"

using namespace powdertwin::shear;
namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 180.0 / M_PI;

// The materials: φlin falls and ffc rises slightly with the consolidation stress, aged powder
// has the higher friction (the paper's Figure 4) at about the same ffc (its Table 1: 6–7).
struct Material {
  std::string key, sample;
  double phiLin[5];
  double ffc[5];
  double steadyRatio;
  double bulkDensity;  // kg/m³ at 3 kPa
};
const double kLevels[5] = {3e3, 4e3, 5e3, 8e3, 10e3};
const Material kOld{"old", "NMC-622 old", {34.0, 33.6, 33.3, 32.6, 32.2}, {6.1, 6.3, 6.5, 6.9, 7.1}, 0.90, 1980};
const Material kNew{"new", "NMC-622 new", {31.0, 30.7, 30.4, 29.8, 29.5}, {6.3, 6.5, 6.7, 7.0, 7.3}, 0.88, 2040};

std::string fmt(double v, int d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", d, v);
  return b;
}

// Expected mean friction coefficients of a locus (noise-free construction).
std::pair<double, double> expectedFriction(const LocusTruth& t) {
  double s = 0, d = 0;
  for (double f : t.shearFractions) {
    const double sigma = f * t.sigmaPre;
    s += t.tauPeakAt(sigma) / sigma;
    d += t.steadyRatio * t.tauPeakAt(sigma) / sigma;
  }
  const double n = static_cast<double>(t.shearFractions.size());
  return {s / n, d / n};
}

nlohmann::json truthJson(const LocusTruth& t) {
  const auto [ms, md] = expectedFriction(t);
  return {{"sigma_pre", t.sigmaPre}, {"tau_pre", t.tauPre},   {"phi_lin_deg", t.phiLin * kDeg}, {"tau_c", t.cohesion},
          {"sigma_t", t.tensileStrength}, {"sigma1", t.sigma1}, {"sigma2", t.sigma2},        {"sigma_c", t.sigmaC},
          {"ffc", t.ffc},               {"phi_e_deg", t.phiE * kDeg}, {"mu_static", ms}, {"mu_dynamic", md},
          {"steady_ratio", t.steadyRatio}};
}

struct Row {
  std::string file, sample, dialect;
  LocusTruth truth;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes the bundled shear-test sample data (data/shear)", "make_shear_data"};
  std::string out = "data/shear";
  std::uint64_t seed = 20240622;
  app.add_option("-o,--out", out, "Output folder");
  app.add_option("--seed", seed, "Seed of the repeat scatter and the sensor noise");
  CLI11_PARSE(app, argc, argv);
  fs::create_directories(out);

  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  nlohmann::json truth;
  truth["program"] = "make_shear_data";
  truth["version"] = powdertwin::kVersion;
  truth["seed"] = seed;
  truth["units"] = {{"stress", "Pa"}, {"angle", "deg"}};
  truth["files"] = nlohmann::json::object();
  std::vector<Row> rows;
  SynthesisOptions synth;  // 1 Hz, 3 Pa shear / 2 Pa normal sensor noise

  auto write = [&](const std::string& name, const std::string& text) {
    powdertwin::writeTextAtomically(fs::path(out) / name, text);
  };
  auto metadataFor = [&](const Material& m, double level, double density, int repeat, bool german) {
    ShearMetadata md;
    md.sample = m.sample;
    md.cell = "XS";
    md.shearArea = 24.0e-4;
    md.preshearNormalStress = level;
    md.bulkDensity = density;
    md.date = german ? "1" + std::to_string(repeat) + ".06.2025" : "2025-06-1" + std::to_string(repeat);
    return md;
  };

  // Repeats of each level: filling the cell anew scatters φlin and ffc a little.
  for (const Material* m : {&kOld, &kNew}) {
    for (int li = 0; li < 5; ++li) {
      for (int r = 1; r <= 3; ++r) {
        const double phi = m->phiLin[li] + 0.4 * unit(rng);
        const double ffc = m->ffc[li] * (1 + 0.05 * unit(rng));
        const LocusTruth t = locusFromFlowability(kLevels[li], phi, ffc, m->steadyRatio, 90.0 + 0.5 * phi);
        ExportStyle style;
        if (m == &kOld) style = r == 1 ? germanSemicolonStyle() : r == 2 ? englishTabStyle() : commaKpaMinutesStyle();
        else style = r == 1 ? forceColumnsStyle() : r == 2 ? englishTabStyle() : germanSemicolonStyle();
        const bool german = style.language == ExportStyle::Language::German;
        ShearSeries s = synthesizeShearTest({t}, synth, rng());
        const double density = m->bulkDensity * (1 + 0.012 * std::log(kLevels[li] / 3e3)) * (1 + 0.004 * unit(rng));
        s.metadata = metadataFor(*m, kLevels[li], density, r, german);
        char level[16];
        std::snprintf(level, sizeof level, "%02dkPa", static_cast<int>(std::lround(kLevels[li] / 1e3)));
        const std::string fixedName = "nmc622-" + m->key + "_" + level + "_r" + std::to_string(r) +
                                      (style.delimiter == ',' ? ".csv" : ".txt");
        write(fixedName, writeShearSeries(s, style));
        truth["files"][fixedName] = {{"sample", m->sample}, {"dialect", style.name}, {"loci", {truthJson(t)}}};
        rows.push_back({fixedName, m->sample, style.name, t});
      }
    }
  }

  // A flow-function run: one file, four consolidations one after another, phases labelled.
  {
    std::vector<LocusTruth> loci;
    for (int li : {0, 2, 3, 4})
      loci.push_back(locusFromFlowability(kLevels[li], kNew.phiLin[li], kNew.ffc[li], kNew.steadyRatio, 90.0 + 0.5 * kNew.phiLin[li]));
    SynthesisOptions o = synth;
    o.labelPhases = true;
    o.finalPreshear = true;
    ShearSeries s = synthesizeShearTest(loci, o, rng());
    s.metadata = metadataFor(kNew, kLevels[0], kNew.bulkDensity, 4, false);
    s.metadata.preshearNormalStress.reset();
    s.metadata.other["Procedure"] = "flow function 3/5/8/10 kPa";
    ExportStyle style = englishTabStyle();
    style.name = "english-tab-phases";
    style.phaseColumn = true;
    style.lidHeight = true;
    const std::string name = "nmc622-new_flowfunction.txt";
    write(name, writeShearSeries(s, style));
    nlohmann::json list = nlohmann::json::array();
    for (const auto& t : loci) {
      list.push_back(truthJson(t));
      rows.push_back({name, kNew.sample, style.name, t});
    }
    truth["files"][name] = {{"sample", kNew.sample}, {"dialect", style.name}, {"loci", list}};
  }

  // Typed tables of evaluated points, as labs key them in: two further repeats at 4 kPa of
  // each material (the points come from segmenting virtual tests, so they carry the noise).
  for (const Material* m : {&kOld, &kNew}) {
    std::vector<ShearPoints> loci;
    nlohmann::json list = nlohmann::json::array();
    std::vector<LocusTruth> truths;
    for (int r = 4; r <= 5; ++r) {
      const double phi = m->phiLin[1] + 0.4 * unit(rng);
      const double ffc = m->ffc[1] * (1 + 0.05 * unit(rng));
      const LocusTruth t = locusFromFlowability(kLevels[1], phi, ffc, m->steadyRatio, 90.0 + 0.5 * phi);
      const auto seg = segmentShearSeries(synthesizeShearTest({t}, synth, rng()));
      loci.push_back(seg.front());
      list.push_back(truthJson(t));
      truths.push_back(t);
    }
    ShearMetadata md = metadataFor(*m, kLevels[1], m->bulkDensity, 4, m == &kOld);
    md.preshearNormalStress.reset();
    md.shearArea.reset();
    ExportStyle style = m == &kOld ? germanSemicolonStyle() : commaKpaMinutesStyle();
    style.name = m == &kOld ? "typed-points-german" : "typed-points-comma-kpa";
    const std::string name = "nmc622-" + m->key + "_04kPa_typed-points" + (m == &kOld ? ".txt" : ".csv");
    write(name, writeShearPointsTable(loci, md, style));
    truth["files"][name] = {{"sample", m->sample}, {"dialect", style.name}, {"loci", list}};
    for (const auto& t : truths) rows.push_back({name, m->sample, style.name, t});
  }
  write("truth.json", truth.dump(2) + "\n");

  // README: how the data were made and the truth of every file.
  std::ostringstream md;
  md << "# Shear-test sample data (virtual RST-01 exports)\n\n"
        "Made by `build/bin/make_shear_data --out data/shear --seed " << seed << "` (source: `tools/recipes/make_shear_data.cpp`,\n"
        "powdertwin " << powdertwin::kVersion << "). Nothing here was measured: each file is the time series a Schulze RST-01 would record\n"
        "for a yield locus constructed from its steady-state Mohr circle, so the evaluation has a known answer.\n\n"
        "## How each test is built\n\n"
        "- Materials: aged (\"old\") and fresh (\"new\") NMC-622 at the paper's pre-shear normal stresses 3, 4, 5, 8 and\n"
        "  10 kPa, three repeats each (filling scatter: φlin ± 0.4°, ffc ± 5 %, seeded). φlin falls and ffc rises\n"
        "  slightly with stress; the aged powder has the higher friction, both are easy-flowing (ffc 6–7.5).\n"
        "- Locus: from σpre, φlin and a target ffc the steady-state circle follows in closed form (sin φe =\n"
        "  (2 ffc sinφ + 1 − sinφ)/(2 ffc − 1 + sinφ)); the pre-shear point lies on it at 90° + φlin/2 seen from the\n"
        "  centre; the locus is the tangent line. σ1, σ2, σc, φe, τc below are those of the construction.\n"
        "- Protocol (1 Hz): pre-shear 90 s to steady state, then per shear point (20, 40, 60, 80 % of σpre) unload\n"
        "  4 s, normal load change 2 s, shear 30 s with the peak (on the locus) at 8 s and a steady value after it\n"
        "  (0.90 × peak old, 0.88 × peak new), unload, back to σpre and re-pre-shear 45 s. Sensor noise: 3 Pa on τ,\n"
        "  2 Pa on σ (Gaussian, seeded). The lid height settles under load.\n"
        "- The shear area of the force-column files is 24.0 cm² (a round figure; use your cell's certificate).\n\n"
        "`reference-series/` is not made by this recipe: two series of another DEM engine's ring shear\n"
        "cell, copied in (its [README](reference-series/README.md)). `shear analyze data/shear` reads this\n"
        "folder's files only, not the subfolder.\n\n"
        "## Dialects\n\n"
        "| dialect | delimiter | decimal | encoding | line end | units | extra |\n|---|---|---|---|---|---|---|\n"
        "| german-semicolon | ; | comma | Latin-1 | CRLF | s, Pa, mm | German names (Zeit, Normalspannung, Schubspannung, Höhe), metadata Probe/Messzelle/Anscherspannung/Schüttdichte |\n"
        "| english-tab | tab | point | UTF-8 | LF | s, Pa (in parentheses) | metadata block |\n"
        "| comma-kpa-min | , | point | UTF-8 + BOM | CRLF | min, kPa | |\n"
        "| force-columns | ; | point | UTF-8 | LF | s, N, mm | normal and shear force; shear area in the metadata |\n"
        "| english-tab-phases | tab | point | UTF-8 | LF | s, Pa, mm | phase column, four consolidations in one file |\n"
        "| typed-points-german | ; | comma | Latin-1 | CRLF | Pa | Messung, σ_an, τ_an, σ_ab, τ_ab, τ_ab,st per row |\n"
        "| typed-points-comma-kpa | , | point | UTF-8 + BOM | CRLF | kPa | Test, σ_pre, τ_pre, σ_sh, τ_sh, τ_steady per row |\n\n"
        "## Truth per file\n\n"
        "Stresses in kPa, angles in degrees. μs and μd are the means over the four shear points of τ_peak/σ and\n"
        "τ_steady/σ. The evaluation (`powdertwin shear analyze data/shear`) must give these within the noise:\n"
        "tests/libanalysis/shear/BundledDataTest.cpp checks σ1 and φlin within 2 %, σc and ffc within 8 %.\n"
        "The same numbers are in `truth.json` (Pa).\n\n"
        "| file | locus | σpre | τpre | φlin | τc | σ1 | σ2 | σc | ffc | φe | μs | μd |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string last;
  int locus = 0;
  for (const auto& r : rows) {
    locus = r.file == last ? locus + 1 : 1;
    last = r.file;
    const auto [ms, mdyn] = expectedFriction(r.truth);
    md << "| " << r.file << " | " << locus << " | " << fmt(r.truth.sigmaPre / 1e3, 2) << " | " << fmt(r.truth.tauPre / 1e3, 3)
       << " | " << fmt(r.truth.phiLin * kDeg, 2) << " | " << fmt(r.truth.cohesion / 1e3, 3) << " | "
       << fmt(r.truth.sigma1 / 1e3, 3) << " | " << fmt(r.truth.sigma2 / 1e3, 3) << " | " << fmt(r.truth.sigmaC / 1e3, 3)
       << " | " << fmt(r.truth.ffc, 2) << " | " << fmt(r.truth.phiE * kDeg, 2) << " | " << fmt(ms, 3) << " | "
       << fmt(mdyn, 3) << " |\n";
  }
  write("README.md", md.str());
  std::cout << "wrote " << rows.size() << " loci in " << truth["files"].size() << " files to " << out << "\n";
  return 0;
}

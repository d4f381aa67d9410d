// SPDX-License-Identifier: Apache-2.0
// powdertwin shear analyze | plot: ring-shear-tester exports -> yield loci, Mohr circles, ffc.
#include <QApplication>
#include <QChart>
#include <QFileInfo>
#include <QString>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gui/charts/ChartExport.h"
#include "gui/charts/ShearCharts.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/shear/ShearCurveComparison.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportReader.h"
#include "libanalysis/shear/ShearFileEvaluation.h"
#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/Commands.h"

namespace powdertwin::cli {

namespace {

namespace fs = std::filesystem;
using namespace powdertwin::shear;
using nlohmann::json;

constexpr double kDeg = 180.0 / M_PI;

struct ReadFlags {
  std::string columns;
  double shearAreaCm2 = 0;
};

ReadOptions readOptions(const ReadFlags& f) {
  ReadOptions o;
  if (!f.columns.empty()) o.columns = parseColumnMapping(f.columns);
  if (f.shearAreaCm2 > 0) o.shearArea = f.shearAreaCm2 * 1e-4;
  return o;
}

void addReadFlags(CLI::App* cmd, ReadFlags& f) {
  cmd->add_option("--columns", f.columns,
                  "Column mapping for layouts the header does not reveal, e.g. 'time=1:s,normal=2:kPa,shear=3:kPa' "
                  "(roles: time normal shear normal-force shear-force height phase sigma-pre tau-pre sigma-sh tau-sh "
                  "tau-steady test; COLUMN is a number from 1 or a header text)");
  cmd->add_option("--shear-area-cm2", f.shearAreaCm2, "Shear area of the cell in cm² (for force columns)")
      ->check(CLI::PositiveNumber);
}

// Folders stand for the exports they hold (*.txt, *.csv, *.tsv, *.dat), in name order.
std::vector<fs::path> expandInputs(const std::vector<std::string>& inputs) {
  std::vector<fs::path> files;
  for (const auto& in : inputs) {
    const fs::path p(in);
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> found;
      for (const auto& entry : fs::directory_iterator(p)) {
        std::string ext = entry.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (entry.is_regular_file() && (ext == ".txt" || ext == ".csv" || ext == ".tsv" || ext == ".dat"))
          found.push_back(entry.path());
      }
      if (found.empty()) throw InputError(in, "the folder holds no shear exports (*.txt, *.csv, *.tsv, *.dat)");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      // A shell glob over a data folder brings its README and truth files along: those are
      // never exports, so say so and pass over them.
      std::string ext = p.extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
      if (ext == ".md" || ext == ".json" || ext == ".png" || ext == ".svg") {
        std::cerr << "powdertwin: note: skipping " << in << " (" << ext << " is documentation, not a shear export)\n";
        continue;
      }
      files.push_back(p);
    }
  }
  if (files.empty()) throw std::invalid_argument("no shear exports among the given files");
  return files;
}

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json meanStdJson(const MeanStd& m) { return {{"mean", num(m.mean)}, {"std", num(m.std)}, {"n", m.count}}; }
json meanStdDeg(const MeanStd& m) { return {{"mean", num(m.mean * kDeg)}, {"std", num(m.std * kDeg)}, {"n", m.count}}; }

struct Analysis {
  std::vector<ShearExport> exports;
  std::vector<EvaluatedLocus> loci;
};

json steadyJson(const SteadyStateCheck& c) {
  if (!c.tested) return json(nullptr);
  return {{"reached", c.reached},     {"drift", num(c.drift)},     {"drift_limit", num(c.limit)},
          {"criterion", num(c.criterion())}, {"noise", num(c.noise)}, {"level", num(c.level)},
          {"window", {num(c.begin), num(c.end)}}};
}

// null when no pre-shear was tested (typed points), else whether all reached steady state.
json preshearSteadyJson(const ShearPoints& p) {
  bool tested = false;
  for (const auto& c : p.preshearChecks) tested = tested || c.tested;
  return tested ? json(p.unsteadyPreshears() == 0) : json(nullptr);
}

}  // namespace

json locusJson(const EvaluatedLocus& l) {
  const auto& r = l.result;
  json points = json::array(), steady = json::array(), pre = json::array(), friction = json::array();
  for (const auto& p : r.points.points) {
    points.push_back({p.sigma, p.tauPeak});
    if (p.hasSteady) steady.push_back({p.sigma, p.tauSteady});
  }
  for (const auto& p : r.points.preshears) pre.push_back({p.sigma, p.tau});
  json checks = json::array(), shears = json::array(), measured = json::array();
  for (std::size_t k = 0; k < r.points.preshears.size(); ++k) {
    const SteadyStateCheck c = k < r.points.preshearChecks.size() ? r.points.preshearChecks[k] : SteadyStateCheck{};
    checks.push_back({{"sigma", r.points.preshears[k].sigma},
                      {"tau", r.points.preshears[k].tau},
                      {"time", k < r.points.preshearTimes.size() ? num(r.points.preshearTimes[k]) : json(nullptr)},
                      {"steady_state", steadyJson(c)}});
  }
  for (std::size_t k = 0; k < r.points.points.size(); ++k) {
    const auto& p = r.points.points[k];
    shears.push_back({{"sigma", p.sigma},
                      {"tau_peak", p.tauPeak},
                      {"time_peak", num(p.timePeak)},
                      {"tau_steady", p.hasSteady ? num(p.tauSteady) : json(nullptr)},
                      {"steady_state", steadyJson(p.steadyCheck)},
                      {"preshear", {p.preshear.sigma, p.preshear.tau}},
                      {"scale_factor", k < r.scaleFactors.size() ? num(r.scaleFactors[k]) : json(nullptr)}});
  }
  for (const auto& p : r.measured.points) measured.push_back({p.sigma, p.tauPeak});
  for (const auto& f : r.friction.points)
    friction.push_back({{"sigma", f.sigma}, {"static", num(f.staticCoefficient)}, {"dynamic", num(f.dynamicCoefficient)}});
  return {{"file", l.source},
         {"sample", l.sample},
         {"locus", l.index + 1},
         {"nominal_sigma_pre", l.nominalPreshear},
         {"sigma_pre", r.points.preshear.sigma},
         {"tau_pre", r.points.preshear.tau},
         {"preshear_points", pre},
         {"points", points},
         {"steady_points", steady},
         {"valid", r.valid()},
         {"problem", r.valid() ? json(nullptr) : json(r.problem)},
         {"sigma1", num(r.sigma1)},
         {"sigma2", num(r.sigma2)},
         {"sigma_c", num(r.sigmaC)},
         {"ffc", num(r.ffc)},
         {"ffc_class", r.valid() ? json(flowabilityClassName(r.ffcClass)) : json(nullptr)},
         {"phi_e_deg", num(r.phiE * kDeg)},
         {"phi_lin_deg", num(r.phiLin * kDeg)},
         {"phi_sf_deg", num(r.phiSf * kDeg)},
         {"tau_c", num(r.tauC)},
         {"sigma_t", num(r.sigmaT)},
         {"r_squared", num(r.locus.rSquared)},
         {"tau_c_std_error", num(r.locus.interceptError)},
         {"phi_lin_std_error_deg", num(r.locus.slopeError / (1 + r.locus.slope * r.locus.slope) * kDeg)},
         {"cohesionless", r.cohesionless},
         {"preshear_steady_state", preshearSteadyJson(r.points)},
         {"preshear_checks", checks},
         {"shear_points", shears},
         {"measured_points", measured},
         {"preshear_scaled", r.preshearScaled},
         {"preshear_above_locus", num(r.preshearAboveLocus)},
         {"preshear_above_locus_tolerance", num(r.aboveLocusTolerance)},
         {"warnings", r.warnings},
         {"friction",
          {{"static_mean", num(r.friction.staticMean)},
           {"dynamic_mean", num(r.friction.dynamicMean)},
           {"preshear", num(r.friction.preshear)},
           {"static_locus_slope", num(r.locus.slope)},
           {"dynamic_locus_slope", r.steadyLocus ? num(r.steadyLocus->slope) : json(nullptr)},
           {"points", friction}}}};
}

namespace {

json toJson(const Analysis& a, const std::vector<RepeatSummary>& repeats, const std::vector<FlowFunction>& flow,
            const ReadFlags& read, const EvaluationOptions& evaluation) {
  json out;
  out["program"] = "powdertwin";
  out["version"] = kVersion;
  out["command"] = "shear analyze";
  out["options"] = {{"columns", read.columns.empty() ? json(nullptr) : json(read.columns)},
                    {"shear_area_cm2", read.shearAreaCm2 > 0 ? json(read.shearAreaCm2) : json(nullptr)},
                    {"scale_to_mean_preshear", evaluation.scaleToMeanPreshear}};
  out["units"] = {{"stress", "Pa"}, {"angle", "deg"}, {"time", "s"}};
  out["phi_sf_definition"] = "arctan(tau_pre / sigma_pre): the steady-state flow point (Schulze, Powders and Bulk Solids, ch. 3)";
  json files = json::array();
  for (const auto& e : a.exports) {
    files.push_back({{"file", e.file},
                     {"kind", e.kind == ShearExport::Kind::TimeSeries ? "time_series" : "evaluated_points"},
                     {"sample", e.metadata.sample},
                     {"cell", e.metadata.cell},
                     {"encoding", e.dialect.encoding},
                     {"line_ending", e.dialect.lineEnding},
                     {"delimiter", e.dialect.delimiter},
                     {"decimal_separator", std::string(1, e.dialect.decimalSeparator)},
                     {"columns", e.dialect.columns},
                     {"rows", e.dialect.rows}});
  }
  out["files"] = files;
  json loci = json::array();
  for (const auto& l : a.loci) loci.push_back(locusJson(l));
  out["loci"] = loci;
  json rep = json::array(), fric = json::array();
  for (const auto& s : repeats) {
    rep.push_back({{"sample", s.sample},
                   {"nominal_sigma_pre", s.nominalPreshear},
                   {"n", s.repeats},
                   {"sigma_pre", meanStdJson(s.sigmaPre)},
                   {"tau_pre", meanStdJson(s.tauPre)},
                   {"sigma1", meanStdJson(s.sigma1)},
                   {"sigma2", meanStdJson(s.sigma2)},
                   {"sigma_c", meanStdJson(s.sigmaC)},
                   {"ffc", meanStdJson(s.ffc)},
                   {"phi_e_deg", meanStdDeg(s.phiE)},
                   {"phi_lin_deg", meanStdDeg(s.phiLin)},
                   {"phi_sf_deg", meanStdDeg(s.phiSf)},
                   {"tau_c", meanStdJson(s.tauC)},
                   {"mu_static", meanStdJson(s.staticFriction)},
                   {"mu_dynamic", meanStdJson(s.dynamicFriction)}});
    fric.push_back({{"sample", s.sample},
                    {"normal_stress", s.nominalPreshear},
                    {"static", meanStdJson(s.staticFriction)},
                    {"dynamic", meanStdJson(s.dynamicFriction)}});
  }
  out["repeats"] = rep;
  out["friction"] = fric;
  json ff = json::array();
  for (const auto& f : flow) {
    json pts = json::array();
    for (const auto& p : f.points) pts.push_back({p.sigma1, p.sigmaC});
    ff.push_back({{"sample", f.sample}, {"points", pts}, {"intercept", num(f.intercept)}, {"slope", num(f.slope)}});
  }
  out["flow_function"] = ff;
  return out;
}

std::string fmt(double v, int decimals) {
  if (!std::isfinite(v)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string pm(const MeanStd& m, double scale, int decimals) {
  if (m.count == 0) return "–";
  std::string s = fmt(m.mean * scale, decimals);
  if (m.count > 1) s += " ± " + fmt(m.std * scale, decimals);
  return s;
}

// Pads to a display width counting UTF-8 characters, not bytes.
std::string pad(const std::string& s, std::size_t width, bool right = false) {
  std::size_t chars = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++chars;
  if (chars >= width) return s;
  const std::string fill(width - chars, ' ');
  return right ? fill + s : s + fill;
}

// The pre-shear steady-state flag of a locus: "yes", "NO 2/4" (unsteady of tested), "–" (typed points).
std::string steadyText(const ShearPoints& p) {
  std::size_t tested = 0;
  for (const auto& c : p.preshearChecks) tested += c.tested ? 1 : 0;
  if (!tested) return "–";
  const std::size_t bad = p.unsteadyPreshears();
  return bad ? "NO " + std::to_string(bad) + "/" + std::to_string(tested) : "yes";
}

std::string toTable(const Analysis& a, const std::vector<RepeatSummary>& repeats, const std::vector<FlowFunction>& flow) {
  std::ostringstream o;
  o << "Shear tests: " << a.exports.size() << " file(s), " << a.loci.size() << (a.loci.size() == 1 ? " yield locus" : " yield loci") << "   (powdertwin "
    << kVersion << ")\n\n";
  std::size_t fileWidth = 4, sampleWidth = 6;
  for (const auto& l : a.loci) {
    fileWidth = std::max(fileWidth, fs::path(l.source).filename().string().size());
    sampleWidth = std::max(sampleWidth, l.sample.size());
  }
  const std::vector<std::pair<std::string, std::size_t>> cols{
      {"σpre", 6}, {"τpre", 6}, {"σ1", 6}, {"σ2", 6}, {"σc", 6}, {"ffc", 5}, {"φe", 5}, {"φlin", 5}, {"φsf", 5},
      {"τc", 6}, {"μs", 5}, {"μd", 5}, {"steady", 6}};
  auto header = [&](const std::vector<std::string>& units) {
    o << pad("file", fileWidth) << "  " << pad("sample", sampleWidth) << "  #";
    for (const auto& [n, w] : cols) o << "  " << pad(n, w, true);
    o << "  class\n" << pad("", fileWidth) << "  " << pad("", sampleWidth) << "   ";
    for (std::size_t i = 0; i < cols.size(); ++i) o << "  " << pad(units[i], cols[i].second, true);
    o << "\n";
  };
  header({"kPa", "kPa", "kPa", "kPa", "kPa", "", "°", "°", "°", "kPa", "", "", "pre"});
  std::vector<std::string> notes;
  for (const auto& l : a.loci) {
    const auto& r = l.result;
    o << pad(fs::path(l.source).filename().string(), fileWidth) << "  " << pad(l.sample, sampleWidth) << "  "
      << l.index + 1;
    const std::vector<std::string> v{fmt(r.points.preshear.sigma / 1e3, 2), fmt(r.points.preshear.tau / 1e3, 2),
                                     fmt(r.sigma1 / 1e3, 2), fmt(r.sigma2 / 1e3, 2), fmt(r.sigmaC / 1e3, 2),
                                     fmt(r.ffc, 2), fmt(r.phiE * kDeg, 1), fmt(r.phiLin * kDeg, 1),
                                     fmt(r.phiSf * kDeg, 1), fmt(r.tauC / 1e3, 3), fmt(r.friction.staticMean, 3),
                                     fmt(r.friction.dynamicMean, 3), steadyText(r.points)};
    for (std::size_t i = 0; i < cols.size(); ++i) o << "  " << pad(v[i], cols[i].second, true);
    o << "  " << (r.valid() ? flowabilityClassName(r.ffcClass) : "INVALID: pre-shear point above the yield locus");
    if (!r.warnings.empty()) o << "  (!" << notes.size() + 1 << ")";
    o << "\n";
    if (!r.warnings.empty()) {
      std::string joined;
      for (const auto& w : r.warnings) joined += (joined.empty() ? "" : "; ") + w;
      notes.push_back(fs::path(l.source).filename().string() + " #" + std::to_string(l.index + 1) + ": " + joined);
    }
  }
  if (!notes.empty()) {
    o << "\n";
    for (std::size_t i = 0; i < notes.size(); ++i) o << "(!" << i + 1 << ") " << notes[i] << "\n";
  }
  if (!repeats.empty()) {
    o << "\nRepeats: mean ± standard deviation (n − 1) per sample and pre-shear normal stress\n";
    o << pad("sample", sampleWidth) << "  " << pad("σpre", 8, true) << "  n  " << pad("ffc", 13, true) << "  "
      << pad("σ1 [kPa]", 13, true) << "  " << pad("σc [kPa]", 13, true) << "  " << pad("φe [°]", 12, true) << "  "
      << pad("φlin [°]", 12, true) << "  " << pad("μs", 15, true) << "  " << pad("μd", 15, true) << "\n";
    for (const auto& s : repeats) {
      o << pad(s.sample, sampleWidth) << "  " << pad(fmt(s.nominalPreshear / 1e3, 1) + " kPa", 8, true) << "  "
        << s.repeats << "  " << pad(pm(s.ffc, 1, 2), 13, true) << "  " << pad(pm(s.sigma1, 1e-3, 2), 13, true) << "  "
        << pad(pm(s.sigmaC, 1e-3, 2), 13, true) << "  " << pad(pm(s.phiE, kDeg, 1), 12, true) << "  "
        << pad(pm(s.phiLin, kDeg, 1), 12, true) << "  " << pad(pm(s.staticFriction, 1, 3), 15, true) << "  "
        << pad(pm(s.dynamicFriction, 1, 3), 15, true) << "\n";
    }
  }
  bool anyFlow = false;
  for (const auto& f : flow) anyFlow = anyFlow || std::isfinite(f.slope);
  if (anyFlow) {
    o << "\nFlow function σc(σ1), least-squares line\n";
    for (const auto& f : flow)
      if (std::isfinite(f.slope))
        o << "  " << pad(f.sample, sampleWidth) << "  σc = " << fmt(f.intercept / 1e3, 3) << " kPa + " << fmt(f.slope, 4)
          << " · σ1   (" << f.points.size() << " loci, σ1 " << fmt(f.points.front().sigma1 / 1e3, 2) << "–"
          << fmt(f.points.back().sigma1 / 1e3, 2) << " kPa)\n";
  }
  return o.str();
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string toCsv(const Analysis& a) {
  std::ostringstream o;
  o << "# powdertwin " << kVersion << " shear analyze; stresses in Pa, angles in degrees\n";
  o << "file,sample,locus,sigma_pre,tau_pre,sigma1,sigma2,sigma_c,ffc,ffc_class,phi_e_deg,phi_lin_deg,phi_sf_deg,tau_c,"
       "sigma_t,mu_static,mu_dynamic,points,valid,problem,preshear_steady_state,cohesionless,preshear_scaled,warnings\n";
  auto n = [](double v) { return std::isfinite(v) ? fmt(v, 6) : std::string(); };
  for (const auto& l : a.loci) {
    const auto& r = l.result;
    o << csvField(l.source) << "," << csvField(l.sample) << "," << l.index + 1 << "," << n(r.points.preshear.sigma) << ","
      << n(r.points.preshear.tau) << "," << n(r.sigma1) << "," << n(r.sigma2) << "," << n(r.sigmaC) << "," << n(r.ffc)
      << "," << (r.valid() ? flowabilityClassName(r.ffcClass) : "") << "," << n(r.phiE * kDeg) << ","
      << n(r.phiLin * kDeg) << "," << n(r.phiSf * kDeg) << "," << n(r.tauC) << "," << n(r.sigmaT) << ","
      << n(r.friction.staticMean) << "," << n(r.friction.dynamicMean) << "," << r.points.points.size() << ","
      << (r.valid() ? "true" : "false") << "," << csvField(r.problem) << ",";
    const json steady = preshearSteadyJson(r.points);
    std::string warnings;
    for (const auto& w : r.warnings) warnings += (warnings.empty() ? "" : "; ") + w;
    o << (steady.is_null() ? "" : steady.get<bool>() ? "true" : "false") << "," << (r.cohesionless ? "true" : "false")
      << "," << (r.preshearScaled ? "true" : "false") << "," << csvField(warnings) << "\n";
  }
  return o.str();
}

struct AnalyzeFlags {
  std::vector<std::string> inputs;
  bool json = false, csv = false, keepGoing = false, scaleToMeanPreshear = false;
  std::string output;
  ReadFlags read;
};

void runAnalyze(const AnalyzeFlags& f) {
  const ReadOptions options = readOptions(f.read);
  EvaluationOptions evaluation;
  evaluation.scaleToMeanPreshear = f.scaleToMeanPreshear;
  const auto files = expandInputs(f.inputs);
  Analysis a;
  std::vector<InputError> errors;
  for (const auto& file : files) {
    try {
      // Only the dialect, the metadata and the loci are reported: a long series is evaluated
      // part by part as it is read and never held whole.
      ShearFileEvaluation evaluated = evaluateShearFile(file, options, {}, evaluation);
      a.exports.push_back(std::move(evaluated.exported));
      a.loci.insert(a.loci.end(), evaluated.loci.begin(), evaluated.loci.end());
    } catch (const InputError& e) {
      errors.push_back(e);
    }
  }
  // Nothing from a run with an unreadable file unless asked for (--keep-going).
  if (errors.size() == 1 && !f.keepGoing) throw errors.front();
  if (!errors.empty() && !f.keepGoing) {
    for (const auto& e : errors) std::cerr << "powdertwin: error: " << e.what() << "\n";
    throw std::invalid_argument(std::to_string(errors.size()) + " of " + std::to_string(files.size()) +
                                " files could not be read; nothing was evaluated");
  }
  for (const auto& e : errors) std::cerr << "powdertwin: error: " << e.what() << "\n";
  const auto repeats = summarizeRepeats(a.loci);
  const auto flow = flowFunctions(a.loci);
  std::string text = f.json ? toJson(a, repeats, flow, f.read, evaluation).dump(2) + "\n" : f.csv ? toCsv(a) : toTable(a, repeats, flow);
  if (f.output.empty()) std::cout << text;
  else writeTextAtomically(f.output, text);
  for (const auto& l : a.loci) {
    if (!l.result.valid())
      std::cerr << "powdertwin: warning: " << l.source << ": locus " << l.index + 1 << ": " << l.result.problem << "\n";
    for (const auto& w : l.result.warnings)
      std::cerr << "powdertwin: warning: " << l.source << ": locus " << l.index + 1 << ": " << w << "\n";
  }
  if (!errors.empty())
    throw std::invalid_argument(std::to_string(errors.size()) + " of " + std::to_string(files.size()) +
                                " files could not be read; the others are reported");
}

struct PlotFlags {
  std::string input, output;
  std::size_t locus = 1;
  int width = 900, height = 680;
  ReadFlags read;
};

// Charts need a QApplication; without a display we render offscreen.
std::unique_ptr<QApplication> ensureApplication() {
  if (QApplication::instance()) return nullptr;
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("QT_QPA_PLATFORM"))
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  static int argc = 1;
  static char name[] = "powdertwin";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QApplication>(argc, argv);
}

void runPlot(const PlotFlags& f) {
  const QString ext = QFileInfo(QString::fromStdString(f.output)).suffix().toLower();
  if (ext != "png" && ext != "svg")
    throw std::invalid_argument("plot file '" + f.output + "': expected the extension .png or .svg");
  const ShearExport ex = readShearExport(f.input, readOptions(f.read));
  const auto loci = evaluateShearExport(ex);
  if (f.locus < 1 || f.locus > loci.size())
    throw std::invalid_argument("--locus " + std::to_string(f.locus) + ": the file holds " + std::to_string(loci.size()) +
                                " yield locus/loci");
  auto app = ensureApplication();
  const auto& chosen = loci[f.locus - 1];
  const std::string name = fs::path(f.input).filename().string();
  const QString sample = QString::fromStdString(ex.metadata.sample.empty() ? name : ex.metadata.sample);
  QString locusTitle = sample + QStringLiteral(" — yield locus, σpre = %1 kPa").arg(chosen.result.points.preshear.sigma / 1e3, 0, 'f', 2);
  if (chosen.result.valid())
    locusTitle += QStringLiteral(", ffc = %1 (%2)").arg(chosen.result.ffc, 0, 'f', 2).arg(flowabilityClassName(chosen.result.ffcClass));
  else
    locusTitle += QStringLiteral(" — INVALID: pre-shear point above the locus");
  std::unique_ptr<QChart> locusChart(charts::yieldLocusChart(chosen.result, locusTitle));
  std::vector<QChart*> figure;
  std::unique_ptr<QChart> seriesChart;
  if (ex.kind == ShearExport::Kind::TimeSeries) {
    std::vector<ShearPoints> points;
    for (const auto& l : loci) points.push_back(l.result.points);
    seriesChart.reset(charts::shearSeriesChart(ex.series, points,
                                               sample + QStringLiteral(" — shear test (%1)").arg(QString::fromStdString(name))));
    figure.push_back(seriesChart.get());
  }
  figure.push_back(locusChart.get());
  charts::exportCharts(figure, QString::fromStdString(f.output), QSize(f.width, f.height));
  std::cout << "wrote " << f.output << " (" << figure.size() << " panel(s), locus " << f.locus << " of " << loci.size()
            << ")\n";
}

struct CompareFlags {
  std::string measured, simulated, plot;
  bool json = false;
  ReadFlags read;  // of the measured file
};

// A simulated test against a measured one over their whole course (the paper's Table 4).
void runCompare(const CompareFlags& f) {
  const ShearExport measured = readShearExport(f.measured, readOptions(f.read));
  const ShearExport simulated = readShearExport(f.simulated);
  for (const ShearExport* ex : {&measured, &simulated})
    if (ex->kind != ShearExport::Kind::TimeSeries)
      throw InputError(ex->file, "holds evaluated points, not a time series: a curve comparison needs the series");
  ShearCurveComparison c;
  try {
    c = compareShearCurves(measured.series, simulated.series);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("cannot compare the curves: ") + e.what());
  }
  if (c.phases.empty())
    throw std::invalid_argument("no phase of " + f.simulated + " pairs with one of " + f.measured +
                                " (pre-shears and shears in another order?)");
  if (!f.plot.empty()) {
    const QString ext = QFileInfo(QString::fromStdString(f.plot)).suffix().toLower();
    if (ext != "png" && ext != "svg")
      throw std::invalid_argument("--plot '" + f.plot + "': expected the extension .png or .svg");
    auto app = ensureApplication();
    const QString title = QStringLiteral("%1 against %2")
                              .arg(QString::fromStdString(fs::path(f.simulated).filename().string()),
                                   QString::fromStdString(fs::path(f.measured).filename().string()));
    std::unique_ptr<QChart> chart(charts::shearComparisonChart(c, title));
    charts::exportCharts({chart.get()}, QString::fromStdString(f.plot), QSize(1100, 560));
  }
  if (f.json) {
    json j = toJson(c);
    j["measured"] = f.measured;
    j["simulated"] = f.simulated;
    if (!f.plot.empty()) j["plot"] = f.plot;
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("measured  %s: %zu sheared phases\n", f.measured.c_str(), c.measuredPhases);
    std::printf("simulated %s: %zu sheared phases\n", f.simulated.c_str(), c.simulatedPhases);
    std::printf("R^2 %.3f over %zu measured samples of %zu paired phases, rms difference %.0f Pa\n", c.r2, c.samples,
                c.phases.size(), c.rmsDifference);
    std::printf("\n  #  phase              sigma meas  sigma sim   tau meas   tau sim       rms  samples\n");
    for (std::size_t k = 0; k < c.phases.size(); ++k) {
      const auto& p = c.phases[k];
      std::printf("%3zu  %-18s %8.0f Pa %8.0f Pa %8.0f Pa %7.0f Pa %6.0f Pa %8zu\n", k + 1, phaseName(p.phase),
                  p.sigmaMeasured, p.sigmaSimulated, p.tauMeasured, p.tauSimulated, p.rmsDifference, p.samples);
    }
    if (!f.plot.empty()) std::printf("\nwrote %s\n", f.plot.c_str());
  }
  for (const auto& w : c.warnings) std::cerr << "powdertwin: warning: " << w << "\n";
}

}  // namespace

void addShearCommands(CLI::App& app) {
  auto* group = app.add_subcommand("shear", "Ring shear tests (Schulze RST-01 exports): yield loci, Mohr circles, ffc");
  group->require_subcommand(1);

  auto analyzeFlags = std::make_shared<AnalyzeFlags>();
  auto* analyze = group->add_subcommand(
      "analyze", "Evaluate shear-test exports: per yield locus σ1, σ2, σc, ffc, φe, φlin, φsf, τc, friction "
                 "coefficients; repeat statistics and flow function across files");
  analyze->add_option("files", analyzeFlags->inputs, "Exports or folders of exports")->required();
  auto* json = analyze->add_flag("--json", analyzeFlags->json, "Machine-readable JSON (stresses in Pa)");
  auto* csv = analyze->add_flag("--csv", analyzeFlags->csv, "One CSV row per yield locus (stresses in Pa)");
  json->excludes(csv);
  analyze->add_option("-o,--output", analyzeFlags->output, "Write to this file (atomically) instead of standard output");
  analyze->add_flag("--keep-going", analyzeFlags->keepGoing,
                    "Report the readable files even when others fail (still exits 2)");
  analyze->add_flag("--scale-to-mean-preshear", analyzeFlags->scaleToMeanPreshear,
                    "Scale each shear point by the locus's mean pre-shear stress over the one before it "
                    "(tau_pre,mean / tau_pre,i; off by default, see docs/shear.md)");
  addReadFlags(analyze, analyzeFlags->read);
  analyze->callback([analyzeFlags] { runAnalyze(*analyzeFlags); });

  auto plotFlags = std::make_shared<PlotFlags>();
  auto* plot = group->add_subcommand("plot", "Plot a shear test: the series with the detected points, and the yield "
                                             "locus with both Mohr circles (PNG or SVG)");
  plot->add_option("file", plotFlags->input, "Shear-test export")->required();
  plot->add_option("-o,--output", plotFlags->output, "Output file, .png or .svg")->required();
  plot->add_option("--locus", plotFlags->locus, "Which yield locus of the file (1 = first)")->check(CLI::PositiveNumber);
  plot->add_option("--width", plotFlags->width, "Width of each panel in pixels")->check(CLI::Range(300, 4000));
  plot->add_option("--height", plotFlags->height, "Height in pixels")->check(CLI::Range(200, 4000));
  addReadFlags(plot, plotFlags->read);
  plot->callback([plotFlags] { runPlot(*plotFlags); });

  auto compareFlags = std::make_shared<CompareFlags>();
  auto* compare = group->add_subcommand(
      "compare", "Compare a simulated shear test with a measured one over their whole course: the R² of every "
                 "measured sample against the simulation at the same moment of the protocol (phases paired in "
                 "order, time mapped through each phase's start, peak and end)");
  compare->add_option("measured", compareFlags->measured, "Measured export (time series)")->required();
  compare->add_option("simulated", compareFlags->simulated, "Simulated export (sim shear --export, sim import --export)")
      ->required();
  compare->add_flag("--json", compareFlags->json, "Machine-readable JSON (stresses in Pa)");
  compare->add_option("--plot", compareFlags->plot, "Overlay of both curves on the measured time axis (.png or .svg)");
  addReadFlags(compare, compareFlags->read);
  compare->callback([compareFlags] { runCompare(*compareFlags); });
}

std::vector<std::filesystem::path> expandShearInputs(const std::vector<std::string>& inputs) {
  return expandInputs(inputs);
}

}  // namespace powdertwin::cli

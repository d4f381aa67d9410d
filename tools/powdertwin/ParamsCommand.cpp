// SPDX-License-Identifier: Apache-2.0
// powdertwin params from-shear | psd | new | check: parameter sets from the tester's exports and
// from a particle sizer's measurement, and checks of parameter files (the one format of
// libanalysis/params).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "libanalysis/common/Figures.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/params/StartValues.h"
#include "libanalysis/common/NumberParsing.h"
#include "libanalysis/common/TextLines.h"
#include "libanalysis/common/Units.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/sizer/SizeDistribution.h"
#include "libanalysis/sizer/SizerFile.h"
#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/Commands.h"
#include "tools/powdertwin/ParameterFlags.h"

namespace powdertwin::cli {
namespace {

using nlohmann::json;

struct FromShearFlags {
  std::vector<std::string> inputs;
  std::string start, output, name;
  bool json = false;
};

void runFromShear(const FromShearFlags& f) {
  std::vector<shear::EvaluatedLocus> loci;
  for (const auto& file : expandShearInputs(f.inputs)) {
    const shear::ShearExport ex = shear::readShearExport(file);
    const auto l = shear::evaluateShearExport(ex);
    loci.insert(loci.end(), l.begin(), l.end());
  }
  const params::ParameterSet base = f.start.empty() ? params::plainModel() : params::readParameterSet(f.start);
  params::ShearStartValues sv;
  try {
    sv = params::startValuesFromShear(loci, base);
  } catch (const std::invalid_argument& e) {
    throw InputError(f.inputs.front(), e.what());
  }
  sv.set.name = f.name.empty() ? "start values from " + std::to_string(sv.loci) + " yield loci" : f.name;
  sv.set.provenance.program = std::string(kProgramName) + " " + kVersion;
  const json set = params::toJson(sv.set);
  if (!f.output.empty()) params::writeParameterSet(f.output, sv.set);
  if (f.json) {
    json r;
    r["parameters"] = set;
    r["loci"] = sv.loci;
    r["static_friction"] = {{"mean", sv.staticFriction}, {"sd", sv.staticSpread}};
    r["dynamic_friction"] = {{"mean", sv.dynamicFriction}, {"sd", sv.dynamicSpread}};
    r["cohesion_energy_density"] = {{"mean", sv.cohesion}, {"sd", sv.cohesionSpread}, {"unit", "J/m^3"}};
    r["notes"] = sv.notes;
    if (!f.output.empty()) r["out"] = f.output;
    std::cout << r.dump(2) << "\n";
    return;
  }
  std::printf("start values from %zu yield loci (%zu files):\n", sv.loci, sv.set.provenance.measurements.size());
  // Each to the digits its spread over the loci leaves.
  std::printf("  particle-particle static friction   mu_s = %s  (tan phi_lin)\n",
              formatWithUncertainty(sv.staticFriction, sv.staticSpread).c_str());
  std::printf("  particle-particle dynamic friction  mu_d = %s  (slope of the steady locus)\n",
              formatWithUncertainty(sv.dynamicFriction, sv.dynamicSpread).c_str());
  std::printf("  cohesion energy density             k    = %s J/m^3  (tau_c)\n",
              formatWithUncertainty(sv.cohesion, sv.cohesionSpread).c_str());
  for (const auto& n : sv.notes) std::printf("  note: %s\n", n.c_str());
  if (f.output.empty()) std::cout << set.dump(2) << "\n";
  else std::printf("wrote %s\n", f.output.c_str());
}

struct PsdFlags {
  std::string file, column, unit, edges, output;
  int classes = 10;
  bool json = false;
  const CLI::App* app = nullptr;
};

// --edges D1,D2,...: in the sizes' unit, or each with its own ("1.05 mm").
std::vector<double> parseEdges(const std::string& text, double unitFactor) {
  std::vector<double> edges;
  std::stringstream ss(text);
  std::string item;
  std::size_t k = 0;
  while (std::getline(ss, item, ',')) {
    ++k;
    if (const auto plain = text::parseNumber(std::string(text::trim(item))))
      edges.push_back(*plain * unitFactor);
    else if (const auto q = units::parseQuantity(item, units::Dimension::Length))
      edges.push_back(*q);
    else
      throw InputError("--edges", 1, k, "expected a size (in the sizes' unit, or such as 1.05mm), got '" + item + "'");
    if (!(edges.back() > 0.0) || (edges.size() > 1 && !(edges.back() > edges[edges.size() - 2])))
      throw InputError("--edges", 1, k, "the edges must be positive and increase, got '" + text + "'");
  }
  if (edges.size() < 2) throw InputError("--edges", "expected at least two edges D1,D2,..., got '" + text + "'");
  return edges;
}

void runPsd(const PsdFlags& f) {
  sizer::SizerReadOptions ro;
  ro.column = f.column;
  ro.unit = f.unit;
  const sizer::SizerMeasurement m = sizer::readSizerFile(f.file, ro);
  const sizer::SizeStatistics st = sizer::sizeStatistics(m.sizes);
  const double unitFactor = m.unit == "mm" ? 1e-3 : 1e-6;
  const bool byEdges = f.app->count("--edges") > 0;
  sizer::ClassTable table;
  try {
    table = byEdges ? sizer::classTable(m.sizes, parseEdges(f.edges, unitFactor), false)
                    : sizer::classTable(m.sizes, sizer::equalWidthEdges(m.sizes, f.classes), false);
  } catch (const std::invalid_argument& e) {
    throw InputError(byEdges ? "--edges" : f.file, e.what());
  }

  // The set written: the one in -o updated (its coarse-graining factor applied to the measured
  // sizes), or a new one from the plain model with the sizes as measured (factor 1).
  params::ParameterSet set = params::plainModel();
  bool updated = false;
  if (!f.output.empty() && std::filesystem::exists(f.output)) {
    set = params::readParameterSet(f.output);
    updated = true;
  } else {
    set.name = "size distribution of " + std::filesystem::path(f.file).filename().string();
    set.particles.coarseGrainingFactor = 1.0;
    set.provenance.measurements = {f.file};
    set.provenance.program = std::string(kProgramName) + " " + kVersion;
  }
  const double cg = set.particles.coarseGrainingFactor;
  set.particles = sizer::withSizeClasses(set.particles, table, cg);
  try {
    params::validate(set);
  } catch (const std::exception& e) {
    throw InputError(f.file, e.what());
  }
  if (!f.output.empty()) params::writeParameterSet(f.output, set);

  if (f.json) {
    json r;
    r["file"] = m.file;
    r["column"] = m.column;
    r["column_number"] = m.columnNumber;
    r["unit"] = m.unit;
    r["unit_from"] = m.unitFrom;
    r["encoding"] = m.encoding;
    r["decimal_separator"] = std::string(1, m.decimalSeparator);
    r["statistics"] = sizer::toJson(st);
    r["table"] = sizer::toJson(table);
    r["coarse_graining_factor"] = cg;
    r["size_distribution"] = params::toJson(set)["particles"]["size_distribution"];
    r["notes"] = m.notes;
    r["program"] = std::string(kProgramName) + " " + kVersion;
    if (!f.output.empty()) {
      r["out"] = f.output;
      r["updated"] = updated;
    }
    std::cout << r.dump(2) << "\n";
    return;
  }
  const char* unitShown = m.unit == "mm" ? "mm" : "µm";
  std::printf("%s: %zu sizes in %s (%s, %s)\n", m.file.c_str(), st.count,
              m.column.empty() ? ("column " + std::to_string(m.columnNumber)).c_str() : ("'" + m.column + "'").c_str(),
              unitShown,
              m.unitFrom == "header" ? "from the header" : m.unitFrom == "option" ? "as --unit says" : "assumed");
  for (const auto& n : m.notes) std::printf("  note: %s\n", n.c_str());
  std::printf("  number-based   d10 %.4f mm   d50 %.4f mm   d90 %.4f mm\n", st.d10 * 1e3, st.d50 * 1e3, st.d90 * 1e3);
  std::printf("  volume-based   d10 %.4f mm   d50 %.4f mm   d90 %.4f mm\n", st.d10v * 1e3, st.d50v * 1e3, st.d90v * 1e3);
  std::printf("  smallest %.4f mm, largest %.4f mm, mean %.4f mm\n", st.min * 1e3, st.max * 1e3, st.mean * 1e3);
  std::printf("  %5s %19s %13s %7s %10s %10s\n", "class", "from - to (mm)", "diameter (mm)", "count", "number", "mass");
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const auto& r = table.rows[k];
    std::printf("  %5zu %9.4f - %7.4f %13.4f %7zu %10.4f %10.4f\n", k + 1, r.lower * 1e3, r.upper * 1e3, r.diameter * 1e3,
                r.count, r.numberFraction, r.massFraction);
  }
  if (table.below + table.above > 0)
    std::printf("  %zu sizes below %.4f mm and %zu above %.4f mm (%.1f %% of the volume) %s\n", table.below,
                table.rows.front().lower * 1e3, table.above, table.rows.back().upper * 1e3,
                100.0 * table.outsideVolumeFraction,
                table.endsTakeOutliers ? "are counted in the end classes" : "are left out (outside the edges)");
  if (!f.output.empty())
    std::printf("%s %s: size_distribution of %zu classes by number fraction%s\n", updated ? "updated" : "wrote",
                f.output.c_str(), set.particles.sizes.size(),
                cg != 1.0 ? (", diameters x " + std::to_string(cg) + " (the set's coarse-graining factor)").c_str() : "");
}

void runCheck(const std::string& file, bool asJson) {
  std::vector<std::string> warnings;
  const params::ParameterSet s = params::readParameterSet(file, &warnings);
  // Both fractions of every class: the set gives one kind, the other is derived.
  const std::vector<double> numbers = params::numberFractions(s.particles);
  if (asJson) {
    json classes = json::array();
    for (std::size_t k = 0; k < s.particles.sizes.size(); ++k)
      classes.push_back({{"diameter_mm", s.particles.sizes[k].diameter * 1e3},
                         {"mass_fraction", s.particles.sizes[k].massFraction},
                         {"number_fraction", numbers[k]}});
    std::cout << json{{"file", file},
                      {"valid", true},
                      {"warnings", warnings},
                      {"parameters", params::toJson(s)},
                      {"size_classes", classes},
                      {"fractions_given", s.particles.fractionsByNumber ? "number" : "mass"}}
                     .dump(2)
              << "\n";
    return;
  }
  for (const auto& w : warnings) std::cerr << "powdertwin: warning: " << w << "\n";
  std::printf("%s: a valid parameter set%s%s\n", file.c_str(), s.name.empty() ? "" : " (", s.name.empty() ? "" : (s.name + ")").c_str());
  if (s.particles.sizes.size() > 1) {
    std::printf("  size classes (%s fractions given, the other derived):\n", s.particles.fractionsByNumber ? "number" : "mass");
    std::printf("  %13s %10s %10s\n", "diameter (mm)", "number", "mass");
    for (std::size_t k = 0; k < s.particles.sizes.size(); ++k)
      std::printf("  %13.4f %10.4f %10.4f\n", s.particles.sizes[k].diameter * 1e3, numbers[k], s.particles.sizes[k].massFraction);
  }
}

}  // namespace

void addParamsCommands(CLI::App& app) {
  auto* group = app.add_subcommand("params", "Parameter sets: start values from shear tests, size distributions from a sizer, checks");
  group->require_subcommand(1);
  auto f = std::make_shared<FromShearFlags>();
  auto* from = group->add_subcommand(
      "from-shear", "Start values (mu_s, mu_d, cohesion) from ring shear exports, as a parameter set");
  from->add_option("exports", f->inputs, "RST-01 exports or folders of them")->required();
  from->add_option("--start", f->start, "parameter set the other values come from (default: the plain model)");
  from->add_option("-o,--out", f->output, "write the parameter set here (atomically)");
  from->add_option("--name", f->name, "name of the set");
  from->add_flag("--json", f->json, "print a JSON result");
  from->callback([f] { runFromShear(*f); });

  // A set from the command line: the plain model (or --params) with the material flags over it.
  auto newFlags = addParameterFlags(*group->add_subcommand(
                                        "new", "Write a parameter set: the plain model (or --params) with the material flags over it"),
                                    true);
  auto* create = group->get_subcommand("new");
  auto newOut = std::make_shared<std::string>();
  auto newName = std::make_shared<std::string>();
  create->add_option("-o,--out", *newOut, "write the parameter set here (atomically)")->required();
  create->add_option("--name", *newName, "name of the set");
  create->callback([newFlags, newOut, newName] {
    params::ParameterSet set = resolveParameters(*newFlags);
    if (!newName->empty()) set.name = *newName;
    params::writeParameterSet(*newOut, set);
    std::printf("wrote %s\n", newOut->c_str());
  });

  auto psd = std::make_shared<PsdFlags>();
  auto* psdCmd = group->add_subcommand(
      "psd", "Size distribution from a particle sizer's file (one size a row): d10/d50/d90, class table, "
             "written into a parameter set's size_distribution");
  psdCmd->add_option("file", psd->file, "the sizer's export FILE.csv (header, one particle a row)")->required();
  psdCmd->add_option("--column", psd->column, "the column of the sizes, by header or number (default: the one that is not an index)");
  psdCmd->add_option("--unit", psd->unit, "unit of the sizes (default: the header's, else um)")->check(CLI::IsMember({"um", "mm"}));
  auto* classesOpt = psdCmd->add_option("--classes", psd->classes, "classes of equal width between the volume-based d1 and d99 (sizes beyond are left out)")
                         ->capture_default_str()
                         ->check(CLI::Range(1, 1000));
  auto* edgesOpt = psdCmd->add_option("--edges", psd->edges, "class edges D1,D2,... in the sizes' unit (or '1.05mm'); sizes outside are left out");
  classesOpt->excludes(edgesOpt);
  psdCmd->add_flag("--json", psd->json, "print a JSON result");
  psdCmd->add_option("-o,--out", psd->output, "write the size distribution into this parameter set (updated if it exists), atomically");
  psd->app = psdCmd;
  psdCmd->callback([psd] { runPsd(*psd); });

  auto file = std::make_shared<std::string>();
  auto asJson = std::make_shared<bool>(false);
  auto* check = group->add_subcommand("check", "Validate a parameter file (every error names the key)");
  check->add_option("file", *file, "parameter set P.json")->required();
  check->add_flag("--json", *asJson, "print the set as read, with its warnings");
  check->callback([file, asJson] { runCheck(*file, *asJson); });
}

}  // namespace powdertwin::cli

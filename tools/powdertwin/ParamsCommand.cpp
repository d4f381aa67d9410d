// SPDX-License-Identifier: Apache-2.0
// powdertwin params from-shear | check: parameter sets from the tester's exports, and checks of
// parameter files (the one format of libanalysis/params).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "libanalysis/common/Figures.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/params/StartValues.h"
#include "libanalysis/shear/ShearEvaluation.h"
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

void runCheck(const std::string& file, bool asJson) {
  std::vector<std::string> warnings;
  const params::ParameterSet s = params::readParameterSet(file, &warnings);
  if (asJson) {
    std::cout << json{{"file", file}, {"valid", true}, {"warnings", warnings}, {"parameters", params::toJson(s)}}.dump(2)
              << "\n";
    return;
  }
  for (const auto& w : warnings) std::cerr << "powdertwin: warning: " << w << "\n";
  std::printf("%s: a valid parameter set%s%s\n", file.c_str(), s.name.empty() ? "" : " (", s.name.empty() ? "" : (s.name + ")").c_str());
}

}  // namespace

void addParamsCommands(CLI::App& app) {
  auto* group = app.add_subcommand("params", "Parameter sets: start values from shear tests, checks");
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

  auto file = std::make_shared<std::string>();
  auto asJson = std::make_shared<bool>(false);
  auto* check = group->add_subcommand("check", "Validate a parameter file (every error names the key)");
  check->add_option("file", *file, "parameter set P.json")->required();
  check->add_flag("--json", *asJson, "print the set as read, with its warnings");
  check->callback([file, asJson] { runCheck(*file, *asJson); });
}

}  // namespace powdertwin::cli

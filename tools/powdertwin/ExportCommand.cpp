// SPDX-License-Identifier: Apache-2.0
// powdertwin export liggghts|lammps PARAMS.json --scene drum|shear: writes a complete input deck
// of a twin's scene (and what it reads) into a folder, from which it runs as written with the
// engine. What the engine cannot express is printed on stderr and in the deck's header.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "libanalysis/common/InputError.h"
#include "libanalysis/export/DrumDeck.h"
#include "libanalysis/export/ExportRecord.h"
#include "libanalysis/export/ShearCellDeck.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "tools/powdertwin/Commands.h"
#include "tools/powdertwin/ParameterFlags.h"
#include "tools/powdertwin/SceneFlags.h"

namespace powdertwin::cli {
namespace {
using nlohmann::json;

struct ExportOptions {
  std::string engine, paramsFile, scene = "drum", folder;
  bool json = false;
};

// Flags of one scene refused for the other, so that a mistyped --scene is not silently ignored.
// A flag of the other scene is refused, not ignored (the lists are those the flags were registered with).
void refuseOtherScene(const CLI::App& cmd, bool drum, const ParameterFlags& flags, const SceneFlags& scene) {
  std::vector<std::string> other = drum ? scene.shearOnly : scene.drumOnly;
  if (!drum) other.insert(other.end(), flags.drumOnly.begin(), flags.drumOnly.end());
  for (const std::string& name : other)
    if (cmd.count(name))
      throw std::invalid_argument(name + " belongs to --scene " + (drum ? "shear" : "drum") + " (this export is --scene " +
                                  (drum ? "drum" : "shear") + ")");
}

void runExport(const ExportOptions& o, ParameterFlags flags, const SceneFlags& scene, const CLI::App& cmd) {
  const exchange::Engine engine = exchange::parseEngine(o.engine);
  if (!flags.paramsFile.empty() && flags.paramsFile != o.paramsFile)
    throw std::invalid_argument("give the parameter set once: as PARAMS.json or with --params");
  flags.paramsFile = o.paramsFile;
  const bool drum = o.scene == "drum";
  refuseOtherScene(cmd, drum, flags, scene);
  const params::ParameterSet set = resolveParameters(flags);

  exchange::ExportedDeck d;
  json sceneJson;
  if (drum) {
    const twin::DrumConditions c = resolveDrumConditions(set, scene, twin::DrumConditions{.spinUp = 0.0, .record = 1.0});
    d = exchange::exportDrumDeck(engine, set, c, o.folder);
    exchange::writeExportRecord(d, twin::withDrumConditions(set, c), "drum");
  } else {
    const twin::ShearCellSetup s = resolveShearSetup(set, scene);
    d = exchange::exportShearCellDeck(engine, set, s, o.folder);
    exchange::writeExportRecord(d, twin::withShearCellSetup(set, s), "shear");
  }
  for (const std::string& c : d.caveats) std::cerr << "export: " << exchange::engineName(engine) << ": " << c << "\n";

  const std::string exe = engine == exchange::Engine::Liggghts ? "liggghts" : "lmp";
  if (o.json) {
    json r = exchange::toJson(d);
    r["scene"] = drum ? "drum" : "shear";
    r["command"] = json::array({exe, "-in", d.deck});
    std::cout << r.dump(2) << "\n";
  } else {
    std::cout << "wrote " << (d.folder / d.deck).string() << " (" << d.particles << " particles, " << d.steps
              << " steps, " << d.files.size() << " files)\n"
              << "run it from inside the folder: cd " << d.folder.string() << " && " << exe << " -in " << d.deck << "\n";
  }
}

}  // namespace

void addExportCommands(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "Write a LIGGGHTS or LAMMPS input deck of a twin's scene (meshes, particles, "
                                           "materials, protocol) into a folder");
  cmd->add_option("engine", o->engine, "liggghts or lammps")->required()->check(CLI::IsMember({"liggghts", "lammps"}));
  cmd->add_option("params", o->paramsFile, "parameter set PARAMS.json (docs/parameters.md)")->required();
  cmd->add_option("--scene", o->scene, "the twin to export")->check(CLI::IsMember({"drum", "shear"}))->capture_default_str();
  cmd->add_option("-o,--output", o->folder, "folder the deck is written into (created)")->required();
  cmd->add_flag("--json", o->json, "print what was written as JSON (deck, particles, files, caveats)");
  auto flags = addParameterFlags(*cmd, true);
  auto scene = addSceneFlags(*cmd, SceneFlagSet::Both);
  cmd->callback([o, flags, scene, cmd] { runExport(*o, *flags, *scene, *cmd); });
}

}  // namespace powdertwin::cli

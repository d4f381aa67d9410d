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
void refuseOtherScene(const CLI::App& cmd, bool drum) {
  static const char* drumOnly[] = {"--rpm", "--spin-up", "--seconds", "--fps", "--length", "--radius", "--fill",
                                   "--settle-seconds", "--end-wall-friction", "--drag-alpha", "--air-frame"};
  static const char* shearOnly[] = {"--inner-radius", "--outer-radius", "--wall-height", "--floor-bars",
                                    "--lid-bars", "--bar-height", "--bar-width", "--particles", "--sigma-pre",
                                    "--fractions", "--shear-speed", "--sample-interval", "--preshear-max",
                                    "--shear-max", "--preshear-min", "--peak-drop", "--relaxation",
                                    "--steady-tolerance"};
  const auto check = [&](const char* const* b, const char* const* e, const char* scene) {
    for (auto p = b; p != e; ++p)
      if (cmd.count(*p))
        throw std::invalid_argument(std::string(*p) + " belongs to --scene " + scene + " (this export is --scene " +
                                    (drum ? "drum" : "shear") + ")");
  };
  if (drum) check(std::begin(shearOnly), std::end(shearOnly), "shear");
  else check(std::begin(drumOnly), std::end(drumOnly), "drum");
}

void runExport(const ExportOptions& o, ParameterFlags flags, const SceneFlags& scene, const CLI::App& cmd) {
  const exchange::Engine engine = exchange::parseEngine(o.engine);
  if (!flags.paramsFile.empty() && flags.paramsFile != o.paramsFile)
    throw std::invalid_argument("give the parameter set once: as PARAMS.json or with --params");
  flags.paramsFile = o.paramsFile;
  const bool drum = o.scene == "drum";
  refuseOtherScene(cmd, drum);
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

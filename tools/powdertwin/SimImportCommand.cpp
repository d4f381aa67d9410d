// SPDX-License-Identifier: Apache-2.0
// powdertwin sim import: another engine's run (LIGGGHTS or LAMMPS, e.g. an exported deck's) read
// back and measured as the embedded twin's runs are: drum dumps through the virtual camera and
// the drum analysis (video, trajectory, JSON), the shear cell's lid record through the shear
// evaluation (RST-01 export, JSON). The scene's conditions come from export.json beside the
// files when the run was exported by PowderTwin, else from --params and the flags.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/VideoFileWriter.h"
#include "libanalysis/export/DrumDumpAnalysis.h"
#include "libanalysis/export/EngineShearRecord.h"
#include "libanalysis/export/ExportRecord.h"
#include "libanalysis/params/ParameterSetJson.h"
#include "libanalysis/shear/ShearEvaluation.h"
#include "libanalysis/shear/ShearExportWriter.h"
#include "libanalysis/twin/ShearTwin.h"
#include "libanalysis/twin/ShearTwinExport.h"
#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/Commands.h"
#include "tools/powdertwin/TrajectoryOutput.h"

namespace powdertwin::cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct ImportOptions {
  std::vector<std::string> files;
  std::string scene = "drum", params, video, out, exportFile;
  double rpm = 0, radius = 0, fps = 0, timeStep = 0, innerRadius = 0, outerRadius = 0;
  bool json = false;
};

// The parameter set: --params, else the export record's, else the plain model.
params::ParameterSet importParameters(const ImportOptions& o, const std::optional<exchange::ExportRecord>& record) {
  if (!o.params.empty()) return params::readParameterSet(o.params);
  if (record) return record->set;
  return params::plainModel();
}

void importDrum(const ImportOptions& o, const CLI::App& cmd) {
  std::vector<fs::path> dumps(o.files.begin(), o.files.end());
  const auto record = exchange::readExportRecord(dumps.front().parent_path());
  const params::ParameterSet set = importParameters(o, record);
  twin::DrumConditions c = twin::drumConditions(set);
  if (cmd.count("--rpm")) c.rpm = o.rpm;
  if (cmd.count("--radius")) c.radius = o.radius;
  if (cmd.count("--fps")) c.fps = o.fps;
  const double dt = cmd.count("--dt") ? o.timeStep : record ? record->timeStep : c.timeStep;
  if (!(dt > 0.0)) throw std::invalid_argument("--dt must be positive");
  const drum::DrumCamera camera = twin::defaultTwinCamera(c.radius);

  std::optional<drum::VideoFileWriter> video;
  if (!o.video.empty()) video.emplace(o.video, c.fps, camera.image, camera.colour);
  exchange::DumpRunHooks hooks;
  if (video) hooks.onFrame = [&](const cv::Mat& frame, long) { video->write(frame); };
  exchange::ImportedDrumRun run;
  std::vector<double> frameTimes;
  const json parameters{{"parameter_set", params::toJson(set)},
                        {"conditions", twin::toJson(c)},
                        {"imported", o.files},
                        {"program", kProgramName},
                        {"powdertwin_version", kVersion}};
  if (!o.out.empty()) {
    dem::TrajectoryInfo info;
    info.parameters = parameters.dump();
    info.timeStep = dt;
    frameTimes = recordTrajectory(
        o.out, info,
        [&](const std::function<void(const dem::Snapshot&)>& sink) {
          hooks.onState = sink;
          run = exchange::analyzeDrumDumps(dumps, c, camera, dt, hooks);
        },
        [&] { return run.particles; });
  } else {
    run = exchange::analyzeDrumDumps(dumps, c, camera, dt, hooks);
  }
  if (video) video->finish();

  const auto& a = run.analysis;
  if (o.json) {
    json r{{"scene", "drum"},
           {"files", o.files},
           {"conditions_from", record && o.params.empty() ? "export.json" : o.params.empty() ? "defaults" : o.params},
           {"frames", run.frames},
           {"particles", run.particles},
           {"first_time", run.firstTime},
           {"last_time", run.lastTime},
           {"time_step", dt},
           {"video", o.video.empty() ? json(nullptr) : json(o.video)},
           {"out", o.out.empty() ? json(nullptr) : json(o.out)},
           {"trajectory_frames", frameTimes.size()},
           {"parameters", parameters},
           {"analysis", drum::toJson(a)}};
    std::cout << r.dump(2) << "\n";
  } else {
    std::printf("imported %ld frames of %zu particles (%.4g s to %.4g s) at %g rpm\n", run.frames, run.particles,
                run.firstTime, run.lastTime, c.rpm);
    std::printf("  centroid %.2f, %.2f px (%.4f, %.4f R), dynamic angle %.2f deg, fill %.3f\n", a.centroidPx.x,
                a.centroidPx.y, a.centroidR.x, a.centroidR.y, a.angleDeg, a.fillFraction);
    if (!o.video.empty()) std::printf("  video %s\n", o.video.c_str());
    if (!o.out.empty()) std::printf("  trajectory %s (%zu frames)\n", o.out.c_str(), frameTimes.size());
  }
}

void importShear(const ImportOptions& o, const CLI::App& cmd) {
  if (o.files.size() != 1) throw std::invalid_argument("--scene shear reads one record (shear_raw.txt)");
  if (!o.video.empty() || !o.out.empty()) throw std::invalid_argument("--video and --out are for --scene drum");
  const fs::path file(o.files.front());
  const auto record = exchange::readExportRecord(file.parent_path());
  const params::ParameterSet set = importParameters(o, record);
  twin::ShearCellSetup s = twin::shearCellSetup(set);
  if (cmd.count("--inner-radius")) s.innerRadius = o.innerRadius;
  if (cmd.count("--outer-radius")) s.outerRadius = o.outerRadius;
  const dem::ShearCellParameters p = twin::shearCellParameters(set, s);
  dem::validate(p);
  shear::ShearSeries series = exchange::readEngineShearRecord(file, dem::shearCellArea(p), dem::shearCellTorqueArm(p));
  series.metadata.sample = set.name.empty() ? "imported shear cell run" : set.name;
  series.metadata.cell = "RST-XS annular cell, " + (record ? record->engine : std::string("engine")) + " run";
  series.metadata.preshearNormalStress = s.sigmaPre;
  if (!o.exportFile.empty()) twin::writeShearTwinExport(o.exportFile, series);
  std::string problem;
  const auto loci = evaluateSimulatedSeries(series, o.exportFile.empty() ? file.string() : o.exportFile, problem);
  if (o.json) {
    json lj = json::array();
    for (const auto& l : loci) lj.push_back(locusJson(l));
    json r{{"scene", "shear"},
           {"files", o.files},
           {"samples", series.size()},
           {"export", o.exportFile.empty() ? json(nullptr) : json(o.exportFile)},
           {"shear_area", dem::shearCellArea(p)},
           {"loci", lj},
           {"evaluation_problem", problem.empty() ? json(nullptr) : json(problem)}};
    std::cout << r.dump(2) << "\n";
  } else {
    std::printf("imported %zu samples (%.3g s) of the shear cell\n", series.size(), series.time.back());
    printLoci(loci, problem);
    if (!o.exportFile.empty()) std::printf("  export %s\n", o.exportFile.c_str());
  }
}

}  // namespace

void addSimImportCommand(CLI::App& group) {
  auto o = std::make_shared<ImportOptions>();
  auto* cmd = group.add_subcommand(
      "import", "Read a LIGGGHTS or LAMMPS run back: drum dumps through the virtual camera and drum analysis, the "
                "shear cell's lid record through the shear evaluation");
  cmd->add_option("files", o->files, "drum: text custom dumps (id type x y z radius, velocities; .gz too), in time "
                                     "order; shear: the deck's record shear_raw.txt")
      ->required();
  cmd->add_option("--scene", o->scene, "what the run simulated")->check(CLI::IsMember({"drum", "shear"}))->capture_default_str();
  cmd->add_option("--params", o->params, "parameter set P.json with the scene's section (default: export.json beside "
                                         "the files, else the plain model)");
  cmd->add_option("--rpm", o->rpm, "drum speed in rev/min (default: the parameter set's)");
  cmd->add_option("--radius", o->radius, "inner drum radius in m (default: the parameter set's)");
  cmd->add_option("--fps", o->fps, "frames per second of the dumps (default: the parameter set's)");
  cmd->add_option("--dt", o->timeStep, "the engine's time step in s (default: export.json's, else the set's)");
  cmd->add_option("--inner-radius", o->innerRadius, "shear cell inner radius in m (default: the parameter set's)");
  cmd->add_option("--outer-radius", o->outerRadius, "shear cell outer radius in m (default: the parameter set's)");
  cmd->add_option("--video", o->video, "render the frames through the virtual camera to OUT.mp4 (or .avi)");
  cmd->add_option("--out", o->out, "trajectory RUN.h5 of the frames (RUN.xdmf is written beside it)");
  cmd->add_option("--export", o->exportFile, "shear: write the series as an RST-01 export OUT.txt");
  cmd->add_flag("--json", o->json, "print the analysis as JSON");
  cmd->callback([o, cmd] {
    if (o->scene == "drum") importDrum(*o, *cmd);
    else importShear(*o, *cmd);
  });
}

}  // namespace powdertwin::cli

// SPDX-License-Identifier: Apache-2.0
// powdertwin drum analyze | overlay | compare: drum videos and images -> bed centroid, dynamic
// angle, fill, expansion, avalanches; experiment versus simulation deviations and overlays.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/drum/DrumOverlay.h"
#include "libanalysis/drum/FroudeNumber.h"
#include "libanalysis/drum/ImageDifference.h"
#include "libanalysis/drum/RecordingName.h"
#include "libanalysis/twin/Instrument.h"
#include "libanalysis/twin/TrajectoryFilm.h"
#include "libdem/io/AtomicFile.h"
#include "powdertwin/Version.h"
#include "tools/powdertwin/Commands.h"

namespace powdertwin::cli {

namespace {

namespace fs = std::filesystem;
using namespace powdertwin::drum;
using nlohmann::json;

struct DrumFlags {
  std::string instrument;   // Instrument.h: the drum's radius, and how pictures are compared
  std::optional<double> rpm;
  std::optional<double> radiusMm;
  std::string drum;         // "cx,cy,r"
  std::string calibration;  // JSON file
  std::string polarity = "auto";
  double window = 0.5;
  double chord = 0.2;
  long maxFrames = -1;
  double avalancheDeg = 0;
};

const twin::Instrument& instrumentOf(const DrumFlags& f) {
  return f.instrument.empty() ? twin::defaultInstrument() : twin::instrument(f.instrument);
}

// The drum's inner radius in m: --radius-mm, else the instrument's when one was named.
std::optional<double> radiusOf(const DrumFlags& f) {
  if (f.radiusMm) return *f.radiusMm * 1e-3;
  if (!f.instrument.empty()) return instrumentOf(f).radius;
  return std::nullopt;
}

void addDrumFlags(CLI::App* cmd, DrumFlags& f) {
  std::vector<std::string> names;
  for (const auto& i : twin::instruments()) names.push_back(i.name);
  cmd->add_option("--instrument", f.instrument,
                  "The drum instrument (" + twin::instrumentNames() +
                      "): its inner radius gives the mm scale, its mask the image difference; --radius-mm overrides")
      ->check(CLI::IsMember(names));
  cmd->add_option("--rpm", f.rpm, "Drum speed in rev/min (default: a '<N>rpm' token in the file name)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--radius-mm", f.radiusMm, "Inner drum radius in mm (for the Froude number and mm output)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--drum", f.drum, "Drum circle in pixels as cx,cy,r (default: found in the first frame)");
  cmd->add_option("--calibration", f.calibration, "Drum circle from a calibration JSON {cx, cy, r} (pixels)");
  cmd->add_option("--polarity", f.polarity, "Bed brightness: auto, dark (dark bed on light drum) or light")
      ->check(CLI::IsMember({"auto", "dark", "light"}));
  cmd->add_option("--window", f.window, "Angle window, fraction of the diameter centred on the axis (0.5)")
      ->check(CLI::Range(0.05, 1.0));
  cmd->add_option("--chord", f.chord, "Flowing-angle chord, fraction of the diameter (0.2 = D/5)")
      ->check(CLI::Range(0.02, 1.0));
  cmd->add_option("--max-frames", f.maxFrames, "Analyse at most this many frames")->check(CLI::PositiveNumber);
  cmd->add_option("--avalanche-deg", f.avalancheDeg, "Angle drop that counts as an avalanche (default: automatic)")
      ->check(CLI::NonNegativeNumber);
}

DrumGeometry parseDrum(const std::string& text) {
  std::stringstream ss(text);
  std::vector<double> v;
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(x))
      throw InputError("--drum", 1, v.size() + 1, "expected cx,cy,r in pixels, got '" + text + "'");
    v.push_back(x);
  }
  if (v.size() != 3 || v[2] <= 0) throw InputError("--drum", "expected cx,cy,r with r > 0, got '" + text + "'");
  return {v[0], v[1], v[2]};
}

DrumAnalysisOptions analysisOptions(const DrumFlags& f, const std::string& input) {
  DrumAnalysisOptions o;
  if (!f.drum.empty() && !f.calibration.empty()) throw std::invalid_argument("give --drum or --calibration, not both");
  if (!f.drum.empty()) o.drum = parseDrum(f.drum);
  if (!f.calibration.empty()) o.drum = loadDrumCalibration(f.calibration);
  o.bed.polarity = f.polarity == "dark"    ? BedPolarity::DarkOnLight
                   : f.polarity == "light" ? BedPolarity::LightOnDark
                                           : BedPolarity::Auto;
  o.windows.angleWindow = f.window;
  o.windows.flowingChord = f.chord;
  o.maxFrames = f.maxFrames;
  o.avalancheThresholdDeg = f.avalancheDeg;
  o.rpm = f.rpm ? f.rpm : drum::rpmFromFileName(input);
  o.radiusM = radiusOf(f);
  if (isatty(STDERR_FILENO)) {
    o.progress = [name = fs::path(input).filename().string()](long done, long total) {
      if (total > 0)
        std::fprintf(stderr, "\r%s: frame %ld of %ld", name.c_str(), done, total);
      else
        std::fprintf(stderr, "\r%s: frame %ld", name.c_str(), done);
      if (total > 0 && done >= total) std::fprintf(stderr, "\n");
      return true;
    };
  }
  return o;
}

json parametersJson(const DrumFlags& f) {
  json p = {{"polarity", f.polarity}, {"angle_window", f.window}, {"flowing_chord", f.chord}};
  if (!f.instrument.empty()) p["instrument"] = f.instrument;
  if (!f.drum.empty()) p["drum"] = f.drum;
  if (!f.calibration.empty()) p["calibration"] = f.calibration;
  if (f.maxFrames > 0) p["max_frames"] = f.maxFrames;
  if (f.avalancheDeg > 0) p["avalanche_deg"] = f.avalancheDeg;
  return p;
}

DrumAnalysis analyse(const std::string& input, const DrumFlags& f) {
  DrumAnalysis a = analyzeDrum(input, analysisOptions(f, input));
  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K");
  return a;
}

std::string fmt(double v, int prec = 2) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, v);
  return buf;
}

void printOne(const DrumAnalysis& a, std::optional<double> expansion) {
  std::cout << "source            " << a.source << "\n"
            << "frames            " << a.frames << " (skipped " << a.skippedFrames << ")"
            << (a.fps > 0 ? ", " : "") << (a.fps > 0 ? fmt(a.fps, 1) : std::string()) << (a.fps > 0 ? " fps" : "")
            << "\n"
            << "drum              centre (" << fmt(a.drum.cx) << ", " << fmt(a.drum.cy) << ") px, r " << fmt(a.drum.r)
            << " px\n"
            << "bed               " << (a.darkBed ? "dark on light" : "light on dark") << ", area " << fmt(a.bedAreaPx, 0)
            << " px, fill " << fmt(a.fillFraction, 3) << "\n"
            << "centroid          (" << fmt(a.centroidPx.x) << ", " << fmt(a.centroidPx.y) << ") px   ("
            << fmt(a.centroidR.x, 4) << ", " << fmt(a.centroidR.y, 4) << ") R from the centre, y down\n";
  if (a.radiusM)
    std::cout << "centroid          (" << fmt(a.centroidR.x * *a.radiusM * 1e3) << ", "
              << fmt(a.centroidR.y * *a.radiusM * 1e3) << ") mm\n";
  std::cout << "dynamic angle     " << fmt(a.angleDeg) << " +- " << fmt(a.angleUncertaintyDeg) << " deg (sd "
            << fmt(a.angleStdDeg) << " over frames)\n"
            << "flowing angle     " << fmt(a.flowingAngleDeg) << " +- " << fmt(a.flowingAngleUncertaintyDeg) << " deg\n"
            << "surface shape     curvature " << fmt(a.curvature, 4) << ", s-shape " << fmt(a.sShape, 4)
            << ", max deviation " << fmt(a.maxDeviationR, 4) << " R\n"
            << "avalanches        " << a.avalanches.count() << " (" << fmt(a.avalanches.frequencyHz) << " /s, mean "
            << fmt(a.avalanches.meanAmplitudeDeg) << " deg, threshold " << fmt(a.avalanches.thresholdDeg) << " deg)\n";
  if (a.rpm) std::cout << "speed             " << fmt(*a.rpm, 1) << " rpm\n";
  if (a.froude) std::cout << "Froude number     " << fmt(*a.froude, 3) << " (" << a.regime << ")\n";
  if (expansion) std::cout << "expansion         " << fmt(*expansion * 100, 1) << " % vs reference\n";
}

void printTable(const std::vector<DrumAnalysis>& runs) {
  std::printf("%-24s %6s %5s %8s %8s %8s %8s %6s %7s %5s %7s %5s %5s %6s %-11s\n", "file", "frames", "skip", "x_px", "y_px",
              "x/R", "y/R", "fill", "angle", "+-", "flow", "+-", "aval", "Fr", "regime");
  for (const auto& a : runs)
    std::printf("%-24s %6ld %5ld %8.2f %8.2f %8.4f %8.4f %6.3f %7.2f %5.2f %7.2f %5.2f %5zu %6s %-11s\n",
                fs::path(a.source).filename().string().c_str(), a.frames, a.skippedFrames, a.centroidPx.x,
                a.centroidPx.y, a.centroidR.x, a.centroidR.y, a.fillFraction, a.angleDeg, a.angleUncertaintyDeg,
                a.flowingAngleDeg, a.flowingAngleUncertaintyDeg,
                a.avalanches.count(), a.froude ? fmt(*a.froude, 3).c_str() : "-",
                a.regime.empty() ? "-" : a.regime.c_str());
}

void writeImage(const std::string& out, const cv::Mat& img) {
  std::string ext = fs::path(out).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg" && ext != ".bmp" && ext != ".tif" && ext != ".tiff")
    throw InputError(out, "output image must end in .png, .jpg, .bmp or .tiff");
  std::vector<uchar> buf;
  if (!cv::imencode(ext, img, buf)) throw std::runtime_error("cannot encode " + out);
  writeTextAtomically(out, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

void writeJsonOut(const json& j, const std::string& out) {
  if (out.empty())
    std::cout << j.dump(2) << "\n";
  else
    writeTextAtomically(out, j.dump(2) + "\n");
}

}  // namespace

void addDrumCommands(CLI::App& app) {
  auto* group = app.add_subcommand("drum", "Rotating-drum videos and images: bed centroid, dynamic angle, overlays");
  group->require_subcommand(1);

  // ---- analyze ----
  {
    auto* cmd = group->add_subcommand(
        "analyze", "Analyse drum videos, image sequences (folder or glob) or images; several inputs give a table");
    static std::vector<std::string> inputs;
    static DrumFlags flags;
    static bool asJson = false, perFrame = false;
    static std::string out, reference, saveCalibration;
    cmd->add_option("INPUT", inputs, "Video (mp4, avi, mov, ...), image folder, glob or image")->required();
    addDrumFlags(cmd, flags);
    cmd->add_flag("--json", asJson, "Print the result as JSON (an array for several inputs)");
    cmd->add_flag("--per-frame", perFrame, "Include every frame's measurements in the JSON");
    cmd->add_option("-o,--output", out, "Write the JSON to this file instead of stdout (implies --json)");
    cmd->add_option("--reference", reference, "Reference run (static or low speed) for the bed expansion");
    cmd->add_option("--save-calibration", saveCalibration, "Save the drum circle found in the (first) input as JSON");
    cmd->callback([] {
      std::optional<DrumAnalysis> ref;
      if (!reference.empty()) ref = analyse(reference, flags);
      std::vector<DrumAnalysis> runs;
      for (const auto& in : inputs) runs.push_back(analyse(in, flags));
      if (!saveCalibration.empty()) saveDrumCalibration(saveCalibration, runs.front().drum);
      std::vector<std::optional<double>> expansion;
      for (const auto& r : runs) expansion.push_back(ref ? std::optional<double>(bedExpansion(r, *ref)) : std::nullopt);
      if (asJson || !out.empty()) {
        json arr = json::array();
        for (std::size_t i = 0; i < runs.size(); ++i) {
          json j = toJson(runs[i], perFrame);
          j["parameters"] = parametersJson(flags);
          if (expansion[i]) {
            j["expansion"] = *expansion[i];
            j["reference"] = reference;
          }
          arr.push_back(j);
        }
        writeJsonOut(runs.size() == 1 ? arr[0] : arr, out);
      } else if (runs.size() == 1) {
        printOne(runs[0], expansion[0]);
      } else {
        printTable(runs);
      }
    });
  }

  // ---- overlay ----
  {
    auto* cmd = group->add_subcommand("overlay", "Overlay experiment (light gray) and simulation (black) beds");
    static std::string exp, sim, out;
    static DrumFlags flags;
    static bool sideBySideFlag = false;
    static long frame = -1;
    cmd->add_option("EXPERIMENT", exp, "Experiment video or image")->required();
    cmd->add_option("SIMULATION", sim, "Simulation video or image (e.g. from the virtual camera)")->required();
    cmd->add_option("-o,--output", out, "Output image (.png, .jpg, .bmp, .tiff)")->required();
    cmd->add_flag("--side-by-side", sideBySideFlag, "Experiment | simulation | overlay panels");
    cmd->add_option("--frame", frame, "Use this frame (from 0) instead of the time-averaged bed")
        ->check(CLI::NonNegativeNumber);
    addDrumFlags(cmd, flags);
    cmd->callback([] {
      DrumFlags f = flags;
      if (frame >= 0) f.maxFrames = frame + 1;
      const DrumAnalysis e = analyse(exp, f);
      const DrumAnalysis s = analyse(sim, f);
      if (frame >= 0 && (e.frames <= frame || s.frames <= frame))
        throw InputError(e.frames <= frame ? exp : sim, "has no frame " + std::to_string(frame));
      const cv::Mat em = frame >= 0 ? e.lastMask : e.meanMask();
      // The simulation's bed in the experiment's picture (its drum circle mapped onto the experiment's).
      DrumAnalysis sMapped = s;
      if (frame >= 0) {
        sMapped.occupancy = cv::Mat::zeros(s.occupancy.size(), CV_32F);
        sMapped.occupancy.setTo(1.0, s.lastMask);
      }
      const cv::Mat sm = simulationMaskOnExperiment(e, sMapped);
      cv::Mat img;
      if (sideBySideFlag) {
        const cv::Mat ef = frame >= 0 ? e.lastFrame : e.referenceFrame;
        cv::Mat sf = frame >= 0 ? s.lastFrame : s.referenceFrame;
        if (sf.size() != ef.size()) sf = cv::Mat(ef.size(), CV_8U, cv::Scalar(128));  // other camera: show mask only
        img = sideBySide(ef, em, sf, sm, e.drum);
      } else {
        img = overlayBeds(em, sm, e.drum);
      }
      writeImage(out, img);
      std::cout << "wrote " << out << " (" << img.cols << "x" << img.rows << ")\n";
    });
  }

  // ---- compare ----
  {
    auto* cmd = group->add_subcommand("compare", "Deviations of a simulation from an experiment (paper Tables 5-7)");
    static std::string exp, sim;
    static DrumFlags flags;
    static bool asJson = false;
    cmd->add_option("EXPERIMENT", exp, "Experiment video or image")->required();
    cmd->add_option("SIMULATION", sim, "Simulation video or image, or a trajectory RUN.h5 of sim drum")->required();
    cmd->add_flag("--json", asJson, "Print the result as JSON");
    addDrumFlags(cmd, flags);
    cmd->callback([] {
      const DrumAnalysis e = analyse(exp, flags);
      const twin::Instrument& inst = instrumentOf(flags);
      const double radiusM = radiusOf(flags).value_or(inst.radius);
      // The simulation: a trajectory filmed at the experiment's geometry (its residence picture
      // of the particles' discs), or a video or image analysed as the experiment is.
      DrumAnalysis s;
      cv::Mat residence;
      if (twin::isTrajectoryFile(sim)) {
        twin::TrajectoryFilm film = twin::filmTrajectory(sim, twin::matchedCamera(e, radiusM));
        s = std::move(film.analysis);
        residence = film.residence;
      } else {
        s = analyse(sim, flags);
        residence = residenceOnExperiment(e, s);
      }
      const DrumComparison c = compareDrums(e, s);
      const ImageDifference d = imageDifference(powderBrightPicture(e), residence, e.drum, radiusM, inst.comparison);
      if (asJson) {
        json j = toJson(c);
        j["image_difference_mm2"] = d.areaMm2;
        j["image_difference"] = toJson(d, inst.comparison);
        j["instrument"] = inst.name;
        j["experiment"] = toJson(e);
        j["simulation"] = toJson(s);
        j["parameters"] = parametersJson(flags);
        j["version"] = powdertwin::kVersion;
        std::cout << j.dump(2) << "\n";
        return;
      }
      std::printf("%-26s %12s %12s %10s\n", "time-averaged", "experiment", "simulation", "deviation");
      std::printf("%-26s %12.2f %12.2f %+9.1f%%\n", "bed centroid x (px)", c.experimentPx.x, c.simulationPx.x,
                  c.deviationPercent.x);
      std::printf("%-26s %12.2f %12.2f %+9.1f%%\n", "bed centroid y (px)", c.experimentPx.y, c.simulationPx.y,
                  c.deviationPercent.y);
      std::printf("%-26s %12.2f %12.2f %+10.2f\n", "dynamic angle (deg)", e.angleDeg, s.angleDeg, c.angleDifferenceDeg);
      std::printf("%-26s %12.2f %12.2f %+10.2f\n", "flowing angle (deg)", e.flowingAngleDeg, s.flowingAngleDeg,
                  c.flowingAngleDifferenceDeg);
      std::printf("%-26s %12.3f %12.3f %+9.1f%%\n", "fill fraction", e.fillFraction, s.fillFraction,
                  c.expansionDifference * 100);
      std::printf("centroid shift (sim - exp): (%+.4f, %+.4f) R, y down\n", c.shiftR.x, c.shiftR.y);
      std::printf("mismatched bed pixels: %.0f px (%.2f %% of the drum)\n", c.mismatchAreaPx, c.mismatchFraction * 100);
      std::printf("image difference: %.1f mm2 inside r2 < %.2g R2 (%.0f px at %.4f mm/px; the mask holds %.0f mm2)\n",
                  d.areaMm2, inst.comparison.radiusSquaredFraction, d.areaPx, d.mmPerPx, d.maskAreaMm2);
    });
  }
}

}  // namespace powdertwin::cli

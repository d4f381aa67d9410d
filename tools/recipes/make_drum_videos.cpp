// SPDX-License-Identifier: Apache-2.0
// make_drum_videos: renders a LIGGGHTS drum dump (custom style with id, x, y, z, radius columns)
// through the virtual lab camera (powdertwin::drum::DrumCamera) into an H.264 mp4.
// Driven by tools/recipes/drum/make_drum_data.sh, which makes data/drum/ (see its README.md).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/videoio.hpp>

#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/DrumCamera.h"
#include "libanalysis/export/EngineDump.h"

namespace fs = std::filesystem;
using powdertwin::InputError;
using powdertwin::drum::DrumCamera;
using powdertwin::drum::DrumParticle;

namespace {

// All snapshots of a LAMMPS/LIGGGHTS text dump, as the camera's particles.
std::vector<std::vector<DrumParticle>> readDump(const std::string& path) {
  std::vector<std::vector<DrumParticle>> snaps;
  powdertwin::exchange::readEngineDump(path, [&](const powdertwin::exchange::DumpSnapshot& s) {
    std::vector<DrumParticle> snap;
    snap.reserve(s.atoms.size());
    for (const auto& a : s.atoms) snap.push_back({a.x, a.y, a.z, a.radius});
    snaps.push_back(std::move(snap));
  });
  return snaps;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render a LIGGGHTS drum dump through the virtual lab camera to an mp4"};
  std::string dump, out;
  bool lab = false;
  std::uint64_t seed = 1;
  double fps = 25.0;
  int size = 400;
  app.add_option("--dump", dump, "LIGGGHTS dump (custom: id type x y z ... radius)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output .mp4")->required();
  app.add_flag("--lab", lab, "lab camera: illumination gradient, sensor noise, slight blur, colour");
  app.add_option("--seed", seed, "noise seed");
  app.add_option("--fps", fps, "frames per second written into the file (the dump interval)");
  app.add_option("--size", size, "image width and height, px")->check(CLI::Range(64, 4096));
  CLI11_PARSE(app, argc, argv);
  try {
    const auto snaps = readDump(dump);
    DrumCamera cam;
    cam.image = {size, size};
    cam.centrePx = {(size - 1) / 2.0, (size - 1) / 2.0};
    cam.drumRadiusPx = 0.425 * size;
    cam.rimWidthPx = 0.035 * size;
    cam.seed = seed;
    if (lab) {
      cam.gradient = 0.30;
      cam.gradientDirectionDeg = 35;
      cam.noiseSigma = 5.0;
      cam.blurSigmaPx = 0.9;
      cam.colour = true;
    }
    fs::path target(out);
    fs::path raw = target;
    raw += ".raw.mp4";
    fs::path fast = target;
    fast += ".part.mp4";
    cv::VideoWriter writer(raw.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps,
                           cam.image, cam.colour);
    if (!writer.isOpened()) throw std::runtime_error("OpenCV cannot write H.264 to " + raw.string());
    for (std::size_t i = 0; i < snaps.size(); ++i) writer.write(renderDrumFrame(snaps[i], cam, static_cast<long>(i)));
    writer.release();
    // Move the index to the front (as cameras that stream do), so a truncated copy still decodes.
    const std::string cmd = "ffmpeg -nostdin -y -loglevel error -i '" + raw.string() +
                            "' -c copy -movflags +faststart '" + fast.string() + "'";
    if (std::system(cmd.c_str()) == 0) {
      fs::remove(raw);
      fs::rename(fast, target);
    } else {
      fs::rename(raw, target);
    }
    std::printf("%s: %zu frames %dx%d at %.1f fps, %s camera, %ju bytes\n", out.c_str(), snaps.size(), size, size, fps,
                lab ? "lab" : "ideal", static_cast<std::uintmax_t>(fs::file_size(target)));
  } catch (const InputError& e) {
    std::cerr << "make_drum_videos: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "make_drum_videos: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

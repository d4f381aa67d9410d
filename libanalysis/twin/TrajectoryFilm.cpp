// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/twin/TrajectoryFilm.h"

#include <algorithm>
#include <cctype>

#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/FrameSource.h"
#include "libanalysis/drum/ResidencePicture.h"
#include "libdem/core/Errors.h"
#include "libdem/io/TrajectoryReader.h"

namespace powdertwin::twin {

bool isTrajectoryFile(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".h5" || ext == ".hdf5";
}

TrajectoryFilm filmTrajectory(const std::filesystem::path& file, const drum::DrumCamera& camera) {
  dem::TrajectoryPositions t;
  try {
    t = dem::readTrajectoryPositions(file);
  } catch (const dem::FileFormatError& e) {
    throw InputError(file.string(), e.what());
  }
  TrajectoryFilm film;
  // The run's conditions, as `sim drum` records them with its parameters.
  try {
    const auto j = nlohmann::json::parse(t.parameters);
    if (j.is_object() && j.contains("conditions"))
      film.conditions = drumConditionsFromJson(JsonFields(j["conditions"], file.string(), "parameters.conditions"));
  } catch (const nlohmann::json::exception&) {
    // A trajectory without readable parameters: the defaults stand.
  }
  drum::ResidencePicture residence(camera);
  std::vector<cv::Mat> gray;
  std::vector<drum::DrumParticle> particles(t.radius.size());
  for (std::size_t k = 0; k < t.position.size(); ++k) {
    for (std::size_t i = 0; i < particles.size(); ++i)
      particles[i] = {t.position[k][i].x(), t.position[k][i].y(), t.position[k][i].z(), t.radius[i]};
    residence.add(particles);
    gray.push_back(drum::toGray8(drum::renderDrumFrame(particles, camera, static_cast<long>(k))));
  }
  DrumConditions c = film.conditions;
  if (t.time.size() >= 2 && t.time.back() > t.time.front())
    c.fps = static_cast<double>(t.time.size() - 1) / (t.time.back() - t.time.front());
  film.analysis = analyzeTwinFrames(gray, c, camera, file.string());
  film.residence = residence.picture();
  film.frames = static_cast<long>(t.position.size());
  return film;
}

}  // namespace powdertwin::twin

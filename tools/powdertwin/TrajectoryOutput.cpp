// SPDX-License-Identifier: Apache-2.0
#include "tools/powdertwin/TrajectoryOutput.h"

#include "libdem/io/AtomicFile.h"

namespace powdertwin::cli {

std::filesystem::path xdmfPath(const std::filesystem::path& out) {
  std::filesystem::path xdmf = out;
  xdmf.replace_extension(".xdmf");
  return xdmf;
}

std::vector<double> recordTrajectory(const std::filesystem::path& out, const dem::TrajectoryInfo& info,
                                     const std::function<void(const std::function<void(const dem::Snapshot&)>& sink)>& simulate,
                                     const std::function<std::size_t()>& particles) {
  std::vector<double> times;
  writeAtomically(out, [&](const std::filesystem::path& tmp) {
    std::unique_ptr<dem::TrajectoryWriter> writer;
    simulate([&](const dem::Snapshot& s) {
      if (!writer) writer = std::make_unique<dem::TrajectoryWriter>(tmp, info, s);
      writer->writeFrame(s);
    });
    if (writer) {
      writer->close();
      times = writer->frameTimes();
    }
  });
  writeTextAtomically(xdmfPath(out), dem::trajectoryXdmf(out.filename().string(), particles(), times));
  return times;
}

}  // namespace powdertwin::cli

// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/DrumBeds.h"

#include <stdlib.h>

#include <cinttypes>
#include <cstdio>
#include <stdexcept>

#include "libanalysis/params/ParameterSetJson.h"
#include "libdem/scenes/DrumScene.h"

namespace powdertwin::calibration {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTag = "powdertwin drum bed ";

// What a bed depends on besides contact parameters: the particles and the drum. A settled bed
// (`turning` false) does not depend on the speed or the protocol; a steady one does.
std::string bedKey(const params::ParameterSet& set, twin::DrumConditions c, bool turning) {
  if (!turning) c.rpm = c.spinUp = c.record = 0.0;
  c.fps = 0.0;  // the camera's, not the bed's
  c.threads = 1;
  return std::string(turning ? "steady " : "settled ") + params::toJson(set)["particles"].dump() +
         twin::toJson(c).dump();
}

// A short name for a key (FNV-1a, 64 bits): the file's; the key itself is in its metadata.
std::string digest(const std::string& key) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char ch : key) h = (h ^ ch) * 1099511628211ULL;
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
  return buf;
}

}  // namespace

DrumBeds::DrumBeds(fs::path folder, int settleThreads) : folder_(std::move(folder)), settleThreads_(std::max(1, settleThreads)) {}

DrumBeds::~DrumBeds() {
  std::error_code ec;
  if (temporary_) fs::remove_all(folder_, ec);
}

fs::path DrumBeds::folder() {
  const std::lock_guard lock(mutex_);
  if (folder_.empty()) {
    std::string pattern = (fs::temp_directory_path() / "powdertwin-drum-beds-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a temporary folder for the drum beds");
    folder_ = pattern;
    temporary_ = true;
  } else {
    fs::create_directories(folder_);
  }
  return folder_;
}

std::string DrumBeds::metadataOf(const std::string& key) const {
  return kTag + key + (owner_.empty() ? "" : "\nmade for " + digest(owner_));
}

DrumBeds::Claim DrumBeds::claim(const std::string& key, const std::string& name, bool mayMake) {
  const fs::path file = folder() / name;
  std::unique_lock lock(mutex_);
  auto it = state_.find(key);
  if (it == state_.end()) {
    // First asked for here: a file of the same key (an interrupted run's) is ready.
    State s = State::None;
    std::error_code ec;
    if (fs::exists(file, ec)) {
      try {
        if (dem::Simulation::readCheckpointMetadata(file) == metadataOf(key)) s = State::Ready;
      } catch (const std::exception&) {
        // unreadable: made again
      }
    }
    it = state_.emplace(key, s).first;
  }
  changed_.wait(lock, [&] { return it->second != State::Making; });
  Claim c{file, key, metadataOf(key), it->second == State::Ready, false};
  if (!c.ready && mayMake) {
    it->second = State::Making;
    c.make = true;
  }
  return c;
}

void DrumBeds::made(const Claim& c, bool ok) {
  if (!c.make) return;
  {
    const std::lock_guard lock(mutex_);
    state_[c.key] = ok ? State::Ready : State::None;
  }
  changed_.notify_all();
}

DrumBeds::Claim DrumBeds::steady(const params::ParameterSet& set, const twin::DrumConditions& c, bool mayMake) {
  const std::string key = bedKey(set, c, true);
  char rpm[32];
  std::snprintf(rpm, sizeof rpm, "%g", c.rpm);
  return claim(key, std::string("steady-") + rpm + "rpm-" + digest(key) + ".ptchk", mayMake);
}

fs::path DrumBeds::settled(const params::ParameterSet& set, const twin::DrumConditions& c,
                           const std::atomic<bool>* cancel) {
  const std::string key = bedKey(set, c, false);
  Claim claimed = claim(key, "settled-" + digest(key) + ".ptchk", true);
  if (claimed.ready) return claimed.file;
  bool ok = false;
  try {
    twin::DrumConditions s = c;
    s.threads = settleThreads_;
    dem::DrumScene scene = dem::buildDrum(twin::drumParameters(set, s));
    dem::RunControl rc;
    rc.cancel = cancel;
    const std::int64_t steps = dem::settleDrum(scene, rc);
    if (!(cancel && cancel->load())) {
      scene.sim.saveCheckpoint(claimed.file, claimed.metadata);
      ok = true;
    }
    settlingParticleSteps_.fetch_add(static_cast<double>(steps) * static_cast<double>(scene.sim.particleCount()));
  } catch (...) {
    made(claimed, false);
    throw;
  }
  made(claimed, ok);
  return ok ? claimed.file : fs::path();
}

}  // namespace powdertwin::calibration

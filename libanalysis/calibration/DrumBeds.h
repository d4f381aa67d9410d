// SPDX-License-Identifier: Apache-2.0
#pragma once
// The beds that the drum simulations of one calibration (or diagnosis) start from, kept as
// checkpoints in one folder:
//   - one settled bed that every speed shares: the drum filled and settled once, as the
//     instrument is filled once and then turned at each speed in turn;
//   - per speed, the steady bed the first simulation at that speed left at the end of its
//     recording, from which later simulations start under their own contact parameters (and a
//     held-out speed from the nearest fitted speed's).
// A bed serves sets with the same particles (sizes, density, stiffness) in the same drum; its
// contact parameters are those of the set that made it. Files are written atomically and carry
// their key in their metadata: in a calibration's out folder a resumed calibration takes the beds
// the interrupted one made (so it goes on as the uninterrupted run would), and never a bed of
// other particles or another drum.
#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/twin/DrumTwin.h"

namespace powdertwin::calibration {

class DrumBeds {
 public:
  // `folder` empty: a temporary folder of its own, removed with the store. `settleThreads`: the
  // engine's threads for the settled bed (the other simulations wait for it meanwhile).
  explicit DrumBeds(std::filesystem::path folder = {}, int settleThreads = 1);
  ~DrumBeds();
  DrumBeds(const DrumBeds&) = delete;
  DrumBeds& operator=(const DrumBeds&) = delete;

  // The settled bed for `set`'s particles in the conditions' drum (speed, spin-up and recording
  // aside): taken from the folder, waited for while another caller makes it, or made now with
  // the set's contact parameters. Throws what the engine throws; empty when cancelled.
  std::filesystem::path settled(const params::ParameterSet& set, const twin::DrumConditions& c,
                                const std::atomic<bool>* cancel);

  struct Claim {
    std::filesystem::path file;
    std::string key;
    std::string metadata;  // what the maker writes into the checkpoint's metadata
    bool ready = false;  // the bed is there: start from it
    bool make = false;   // the caller makes it (and calls made() whatever happens)
  };
  // The steady bed at the conditions' speed: ready, or waited for while being made, or (none
  // yet and `mayMake`) claimed for the caller to make.
  Claim steady(const params::ParameterSet& set, const twin::DrumConditions& c, bool mayMake = true);
  // The claimed bed was written (`ok`) or not (another caller may then make it).
  void made(const Claim& claim, bool ok);

  // What the beds belong to (a calibration's history header): a bed in the folder that another
  // calibration made is made again. Set before the first bed is asked for.
  void setOwner(const std::string& owner) { owner_ = owner; }

  // Steps the settled beds made here took (particle count times steps: their cost).
  double settlingParticleSteps() const { return settlingParticleSteps_.load(); }
  std::filesystem::path folder();

 private:
  enum class State { None, Making, Ready };
  Claim claim(const std::string& key, const std::string& name, bool mayMake);
  std::string metadataOf(const std::string& key) const;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, State> state_;
  std::filesystem::path folder_;
  bool temporary_ = false;
  std::string owner_;
  int settleThreads_ = 1;
  std::atomic<double> settlingParticleSteps_{0.0};
};

}  // namespace powdertwin::calibration

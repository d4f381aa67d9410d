// SPDX-License-Identifier: Apache-2.0
#pragma once
// The rotating-drum twin: a parameter set and the measured conditions in, footage of the
// virtual camera and its drum analysis out. The frames go through the same analysis as lab
// footage (analyzeFrames), so a difference from a measurement is physics, not code.
//
// One run: fill and settle the drum (DrumScene), turn it at rpm for spinUp seconds, then record
// `record` seconds: a frame of the virtual camera every 1/fps s from the start of the recorded
// part to its end (both included), and optionally the particle states for a trajectory file.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "libanalysis/common/JsonFields.h"
#include "libanalysis/drum/BedDrift.h"
#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/DrumCamera.h"
#include "libanalysis/params/ParameterSet.h"
#include "libanalysis/twin/Instrument.h"
#include "libdem/scenes/DrumScene.h"

namespace powdertwin::twin {

// The drum and the run: the "drum" scene section of a parameter set (keys in docs/parameters.md),
// and the condition a measurement was made at.
struct DrumConditions {
  // The instrument (Instrument.h) whose drum this is: its preset gave radius, length, the end
  // walls' motion and the direction, which keys or flags given after it override.
  std::string instrument = "paper-drum";
  double radius = 0.027;          // m, inner radius
  double length = 0.012;          // m, axial length
  bool endWallsTurn = true;       // the end walls turn with the mantle
  bool clockwise = true;          // rpm > 0 turns the drum clockwise in the camera's picture
  double fill = 0.5;              // bulk fill fraction of the drum volume
  double packingFraction = 0.60;  // bulk packing assumed for the particle count
  std::int64_t particles = 0;     // an exact particle count instead of the fill's (0: from the fill)
  double rpm = 44.0;
  double spinUp = 1.5;            // s of rotation before recording
  double record = 2.0;            // s recorded
  double fps = 25.0;              // frames of the virtual camera per second
  // s: 1/32000 s, 18.6 % of the Rayleigh time (eq. 17) of the plain model's 2 mm spheres
  // (E 5 MPa, nu 0.3, 4700 kg/m^3: 1.68e-4 s), below the engine's 20 % limit, and a whole
  // number of steps per millisecond (frames at 25 fps every 1280 steps). 2e-5 s (12 %) costs
  // 1.56 times the steps for the same bed (docs/drum.md, "The twin's speed"). Harder or
  // smaller particles need a smaller step (the engine refuses more than 20 % and says so).
  double timeStep = 3.125e-5;
  bool forceTimeStep = false;     // accept a time step above 20 % of the Rayleigh time
  double settleTime = 0.25;       // s, at most
  double skin = 1e-3;             // m, neighbour-list skin
  std::uint64_t seed = 32452843;  // particle placement
  int threads = 1;
};

// Reads the keys of a "drum" section over `base` (unknown keys refused); an "instrument" key
// applies that instrument's preset first, the section's other keys then override it.
DrumConditions drumConditionsFromJson(JsonFields fields, DrumConditions base = {});
// The conditions with an instrument's drum: its name, radius, length, end walls and direction.
DrumConditions withInstrument(DrumConditions c, const Instrument& instrument);
// The camera that films these conditions by default: the instrument's, its metres per pixel
// following the conditions' radius when that was changed.
drum::DrumCamera conditionsCamera(const DrumConditions& c);
// The conditions of a parameter set's "drum" section (the defaults where it has none).
DrumConditions drumConditions(const params::ParameterSet& set, DrumConditions base = {});
nlohmann::json toJson(const DrumConditions& c);

// The engine's drum set-up for a parameter set under these conditions.
dem::DrumParameters drumParameters(const params::ParameterSet& set, const DrumConditions& c);

// The set with the conditions stored as its "drum" scene section (what `sim drum --params` reads).
params::ParameterSet withDrumConditions(params::ParameterSet set, const DrumConditions& c);

// The camera of the twin by default: 400 x 400 px, drum centre (199.5, 199.5), inner radius
// 170 px, powder dark on a light background, the drum turning clockwise in the picture.
drum::DrumCamera defaultTwinCamera(double drumRadiusM = 0.027);
// A camera that sees the drum where an analysed lab video does: image size, centre, radius,
// and the bed's polarity (light bed on a dark drum when the lab's is).
drum::DrumCamera matchedCamera(const drum::DrumAnalysis& lab, double drumRadiusM);

// Where a run stands: its phase ("settling", "spin-up", "recording") and the steps of that phase
// already run. A run continues from a checkpoint of such a point exactly as it would have gone
// on. The recorded part is kept only whole (its frames and states go to files that are
// written whole), so a run stopped while recording continues from the start of the recording.
struct DrumRunPoint {
  std::string phase = "settling";
  std::int64_t steps = 0;
};

struct DrumTwinHooks {
  // Every recorded frame of the camera as rendered (gray, or BGR for a colour camera).
  std::function<void(const cv::Mat& frame, long index)> onFrame;
  // Particle states every `stateInterval` s of the recorded part (for trajectories, live views).
  std::function<void(const dem::Snapshot& state)> onState;
  double stateInterval = 0.0;     // 0 = no states
  // Phase ("settling", "spin-up", "recording") and its fraction done.
  std::function<void(const char* phase, double fraction)> progress;
  // The simulation itself at the same moments (a live view takes snapshots from it).
  std::function<void(const dem::Simulation& sim, const char* phase)> watch;
  const std::atomic<bool>* cancel = nullptr;
  // Instead of settling and spinning up: put the scene into a saved state (a checkpoint) from
  // which recording starts at once.
  std::function<void(dem::DrumScene& scene)> restore;
  // Instead of settling only: put a settled bed into the scene (e.g. one another engine
  // settled, so that a comparison sees the rotation alone); spin-up and recording follow.
  std::function<void(dem::DrumScene& scene)> settled;
  // Called with the scene at the end of the recording (e.g. to write a checkpoint).
  std::function<void(const dem::DrumScene& scene)> finished;
  // Crash safety: called every few hundred steps of settling and spin-up with `mustWrite`
  // false (the hook writes when it is due, e.g. every minute), and with `mustWrite` true at the
  // start of the recording and when the run is cancelled before it.
  std::function<void(const dem::Simulation& sim, const DrumRunPoint& at, bool mustWrite)> checkpoint;
  // Instead of starting afresh: load what `checkpoint` wrote and say where it stood; the run
  // goes on from there (not combined with restore or settled).
  std::function<DrumRunPoint(dem::DrumScene& scene)> resume;
  // The drift check decides the spin-up: while a recording drifts (BedDrift) and the spin-up
  // so far is shorter than the conditions' spinUp, that recording counts as spin-up and another
  // is recorded (onFrame and onState see every recording). For a run from a bed that was already
  // turning (a steady bed of other parameters or another speed), whose short spin-up is enough
  // when the change is small and is lengthened only when the bed says it was not.
  bool recordUntilSteady = false;
};

struct DrumTwinResult {
  drum::DrumAnalysis analysis;    // of the recorded frames, drum circle as the camera placed it
  // The recorded frames' particles as discs in the camera's picture, counted and scaled to 0-255
  // (drum/ResidencePicture.h): what the image difference compares with a photograph.
  cv::Mat residence;
  drum::BedDrift drift;           // of the recorded frames: is the bed steady?
  std::size_t particles = 0;
  std::int64_t steps = 0;         // settling + spin-up + recording
  std::int64_t settlingSteps = 0; // of those, settling (0 for a run from a settled or steady bed)
  std::int64_t spinUpSteps = 0;   // of those, spin-up run now (recordings that drifted included)
  int recordings = 1;             // recordings made (more than one: recordUntilSteady lengthened the spin-up)
  long frames = 0;
  double simulatedSeconds = 0.0;  // rotation time
  double endTime = 0.0;           // the simulation's clock at the end (settling included)
  double wallSeconds = 0.0;
  std::string runFolder;          // where an external engine or a SLURM job ran ("" for the embedded twin here)
  bool cancelled = false;
};

// Particle states as the camera takes them (positions and radii).
std::vector<drum::DrumParticle> cameraParticles(const dem::Snapshot& state);
// The frame the twin's camera records of particle states (gray or BGR, as the camera says).
cv::Mat renderTwinFrame(const dem::Snapshot& state, const drum::DrumCamera& camera, long index);
// The drum analysis runDrumTwin makes of recorded gray frames: the camera's drum circle, the
// conditions' rpm and radius. Frames of another engine's states go through it unchanged.
drum::DrumAnalysis analyzeTwinFrames(const std::vector<cv::Mat>& gray, const DrumConditions& conditions,
                                     const drum::DrumCamera& camera, const std::string& source = "drum twin");

// Why the spin-up is too short for the speed ("" when it is not): a bed from rest needs the drum
// to turn about a quarter turn before its surface reaches its steady angle and its flowing layer
// forms; the recording's drift (DrumTwinResult::drift) says whether it did.
std::string spinUpWarning(const DrumConditions& conditions);

// Throws dem::ParameterError (bad parameters, a time step beyond the stability limit) and
// dem::DivergenceError (a run that blows up).
DrumTwinResult runDrumTwin(const params::ParameterSet& set, const DrumConditions& conditions,
                           const drum::DrumCamera& camera, const DrumTwinHooks& hooks = {});

}  // namespace powdertwin::twin

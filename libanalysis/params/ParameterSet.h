// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one parameter set of PowderTwin: what a calibration produces and hands on, what the
// twins, the command line, the desktop application and the exported decks all read. The
// values are SI; the JSON form (ParameterSetJson.h) carries units.
//
// Contacts are given per pair, as the paper's Tables 2 and 3: particle-particle, and
// particle-wall for each kind of wall. "wall" is the surface that drives or holds the bulk:
// the drum's cylindrical shell, the shear cell's trough and lid; "end_walls" are the drum's
// transparent end plates (the shear cell has none).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libdem/core/Material.h"

namespace powdertwin::params {

// One contact pair's properties (the same fields as dem::PairProperties, in which they reach
// the engine; the rolling model is kept even while the coefficient is 0).
using ContactParameters = dem::PairProperties;

struct SizeClass {
  double diameter = 0.002;   // m, simulated (coarse-grained) diameter
  double massFraction = 1.0;
};

struct ParticleParameters {
  std::vector<SizeClass> sizes{{0.002, 1.0}};
  // The set was given by number fractions (a sizer's counts): its JSON keeps them so; the mass
  // fractions above are derived from them (massFractionsFromNumbers).
  bool fractionsByNumber = false;
  double coarseGrainingFactor = 200.0;  // d_sim / d_real (paper eq. 18): 10 µm -> 2 mm
  double density = 4700.0;              // kg/m^3
  double youngsModulus = 5e6;           // Pa
  double poissonRatio = 0.3;
};

enum class AirFrame : std::uint8_t {
  Lab,   // air at rest in the lab: w_p of eq. 21 is the particle's velocity
  Drum,  // air turning with the drum: w_p relative to omega x r
};

struct DragParameters {
  double alphaCG = 0.0;          // coarse-graining correction of eq. 21; 0 = no drag
  AirFrame frame = AirFrame::Lab;
  double airDensity = 1.204;     // kg/m^3
  double airViscosity = 1.81e-5; // Pa s
};

// Where a parameter set came from, recorded with every set a program writes.
struct Provenance {
  std::vector<std::string> measurements;  // files it was calibrated on
  std::string objective;                  // what was minimised
  std::string program;                    // "PowderTwin 0.2.0"
  std::optional<std::uint64_t> seed;
  std::string date;                       // ISO 8601
  std::string note;                       // free text (e.g. "paper Table 2, 4 kPa")
};

struct ParameterSet {
  std::string name;
  ParticleParameters particles;
  ContactParameters particleParticle{0.5, 0.6, 0.6, 0.0, dem::RollingModel::EPSD2, 0.0};
  ContactParameters wall{0.5, 0.3, 0.3, 0.0, dem::RollingModel::EPSD2, 0.0};
  ContactParameters endWalls{0.5, 0.1, 0.1, 0.0, dem::RollingModel::EPSD2, 0.0};
  DragParameters drag;
  Provenance provenance;
  // Scene settings kept with the set ("drum", "shear_cell": geometry and run settings); each
  // scene reads its own section with its own keys (DrumTwin.h, ShearTwin.h).
  nlohmann::json scenes = nlohmann::json::object();
};

// The plain model: the reference drum's set-up (LIGGGHTS decks of tools/recipes and tests),
// Hertz-Mindlin, e = 0.5, mu 0.6 / 0.3 / 0.1, no rolling resistance, cohesion or drag.
ParameterSet plainModel();

// Checks every value; throws dem::ParameterError naming the key ("particle_particle.
// restitution") and what was expected. Returns warnings: values the embedded engine accepts
// but an exported deck would not (a Young's modulus outside LIGGGHTS' 5e6-1e9 Pa).
std::vector<std::string> validate(const ParameterSet& set);

// Mean particle volume of the size distribution (m^3; mass fractions by volume at one density).
double meanParticleVolume(const ParticleParameters& p);

// Number and mass fractions of discrete classes at one density: n_k is proportional to m_k / d_k^3
// and m_k to n_k d_k^3 (each normalised to add up to 1).
std::vector<double> numberFractions(const ParticleParameters& p);
std::vector<double> massFractionsFromNumbers(const std::vector<double>& diameters, const std::vector<double>& numbers);

}  // namespace powdertwin::params

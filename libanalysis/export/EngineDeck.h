// SPDX-License-Identifier: Apache-2.0
#pragma once
// Input decks for the engines a lab runs its production simulations on: LIGGGHTS 3.8 (Debian's
// `liggghts`, `pair_style gran`) and LAMMPS (Debian's `lammps`, `pair_style granular`). A deck is
// written into a folder with everything it reads (particle data, meshes) and runs from inside it
// as written (`liggghts -in DECK`, `lmp -in DECK`). What an engine cannot express of a
// parameter set is listed in the deck's header and in ExportedDeck::caveats, never dropped
// silently. The scenes' decks are in DrumDeck.h and ShearCellDeck.h.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "libanalysis/params/ParameterSet.h"
#include "libdem/sim/Simulation.h"

namespace powdertwin::exchange {

enum class Engine { Liggghts, Lammps };

// "liggghts" / "lammps"; parseEngine throws std::invalid_argument for anything else.
const char* engineName(Engine e);
Engine parseEngine(const std::string& name);

struct ExportedDeck {
  Engine engine = Engine::Liggghts;
  std::filesystem::path folder;
  std::string deck;                  // file name of the input deck in folder
  std::string dump;                  // file name of the particle dump it writes
  std::vector<std::string> files;    // every file written, deck first
  std::int64_t particles = 0;
  double timeStep = 0.0;             // s
  std::int64_t steps = 0;            // the whole run
  double dumpInterval = 0.0;         // s between dumped frames
  std::vector<std::string> caveats;  // what the engine does not reproduce of the twin
};

// A deck about to be written into folder (created; InputError when it cannot be).
ExportedDeck startDeck(Engine engine, const std::filesystem::path& folder, std::string deck, std::string dump);
// Writes a text file of the deck (InputError naming it when that fails).
void writeDeckFile(const std::filesystem::path& file, const std::string& text);

// The engine's atom types: one per size class of the parameter set (1..K), then the walls.
struct AtomTypes {
  int classes = 1;
  int wallType(int wall) const { return classes + 1 + wall; }
  int total(int walls) const { return classes + walls; }
};

// The size class (0-based) of a particle radius: the nearest class diameter.
int sizeClassOf(const params::ParticleParameters& p, double radius);

// A sphere of a wall made of spheres (a deck for an engine without moving meshes).
struct WallSphere {
  int type = 0;
  double radius = 0.0, density = 0.0;
  dem::Vec3 x = dem::Vec3::Zero();
};

// Writes the particles of a snapshot as a data file (atom_style granular / sphere: id type
// diameter density x y z, then velocities and spins) in the box lo..hi with `types` atom types,
// then the wall spheres (at rest).
void writeParticleData(const std::filesystem::path& file, const dem::Snapshot& state, const params::ParticleParameters& p,
                       const AtomTypes& types, int wallTypes, const dem::Vec3& lo, const dem::Vec3& hi,
                       const std::vector<WallSphere>& walls = {});

// The restitution coefficient LAMMPS' Tsuji damping must be given for the damping force of
// LIGGGHTS' (and the embedded engine's) Hertz law with restitution e: both are
// eta = c sqrt(m* k a), with c = 2 sqrt(5/6) |beta(e)| sqrt(2 / (4/3)) here and Tsuji's
// polynomial alpha(e') there; solved for e' by bisection. e = 0.5 -> 0.36665.
double tsujiRestitution(double e);

// The tangential stiffness 8 G* a of a Hertz-Mindlin contact between two equal spheres of the
// set's mean diameter carrying `load` N (LAMMPS' rolling spring is constant, LIGGGHTS' epsd2
// follows the contact).
double representativeTangentialStiffness(const params::ParticleParameters& p, double load);

// The contact pair between atom types i and j (1-based).
using PairOf = std::function<const dem::PairProperties&(int i, int j)>;

// LIGGGHTS' contact: the `fix property/global` lines of the materials for `types` atom types,
// and the model ("model hertz tangential history [cohesion sjkr] [rolling_friction epsd2|cdt]")
// for pair_style gran and wall/gran. Adds what LIGGGHTS cannot express to caveats.
struct LiggghtsContact {
  std::string properties;
  std::string model;
};
LiggghtsContact liggghtsContact(const params::ParticleParameters& p, int types, const PairOf& pairOf,
                                std::vector<std::string>& caveats);

// LAMMPS' `pair granular` model of one pair ("hertz/material E e nu damping tsuji tangential
// mindlin NULL ratio mu [rolling sds k 0 mu_r]"), for pair_coeff and wall/gran/region. Adds
// what LAMMPS cannot express to caveats.
std::string lammpsContact(const params::ParticleParameters& p, const dem::PairProperties& pair, const std::string& who,
                          std::vector<std::string>& caveats);

// Adds a caveat once.
void addCaveat(std::vector<std::string>& caveats, const std::string& c);

// A number in a deck: shortest form that reads back exactly.
std::string num(double v);

// The deck's header: what it is, the commands that run it, and the caveats.
std::string deckHeader(const std::string& title, const ExportedDeck& d, const std::vector<std::string>& usage);

}  // namespace powdertwin::exchange

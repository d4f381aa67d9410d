// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/DrumDeck.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "libanalysis/common/Figures.h"
#include "libanalysis/common/InputError.h"
#include "libdem/walls/MeshShapes.h"

namespace powdertwin::exchange {
namespace fs = std::filesystem;

namespace {


std::int64_t stepsOf(double seconds, double dt) { return static_cast<std::int64_t>(std::llround(seconds / dt)); }

// The shell as facets: 180 around (a sagitta of 4 um on the 27 mm drum), axial slices of at most
// 6 mm so the triangles stay well shaped; normals towards the axis; axis along y from 0 to L.
dem::TriangleMesh shellMesh(double radius, double length) {
  dem::TriangleMesh m;
  const int slices = std::max(1, static_cast<int>(std::ceil(length / 0.006)));
  for (int k = 0; k < slices; ++k) dem::addTube(m, radius, length * k / slices, length * (k + 1) / slices, 180, true);
  m.pose = dem::MeshPose(dem::MeshRotation(Eigen::AngleAxisd(-std::numbers::pi / 2, dem::Vec3::UnitX())), dem::Vec3::Zero());
  return m;
}

// An end plate: a square in the plane y, reaching past the shell, normal +y (front) or -y (back).
dem::TriangleMesh plateMesh(double radius, double y, bool front) {
  dem::TriangleMesh m;
  const double h = radius + 0.0012;
  const dem::Vec3 a(-h, y, -h), b(-h, y, h), c(h, y, h), d(h, y, -h);
  if (front) dem::addQuad(m, a, b, c, d);
  else dem::addQuad(m, a, d, c, b);
  return m;
}

// Air drag of eqs. 21-22 on every size class: F = -alpha rho pi d^2/24 (sqrt(72 nu/d) + sqrt|w|)^2 w,
// w the particle's velocity relative to the air (turning at v_Om about +y once the drum does when
// the air turns with it).
std::string dragBlock(const params::ParameterSet& set, int classes) {
  const params::DragParameters& g = set.drag;
  std::ostringstream s;
  s << "# air drag of eqs. 21-22 (no drag model is built in: fix addforce with atom-style variables)\n"
    << "variable Om equal 0.0\n"
    << "variable wx atom vx-v_Om*z\nvariable wy atom vy\nvariable wz atom vz+v_Om*x\n"
    << "variable w atom sqrt(v_wx*v_wx+v_wy*v_wy+v_wz*v_wz)\n";
  for (int k = 0; k < classes; ++k) {
    const double d = set.particles.sizes[static_cast<std::size_t>(k)].diameter;
    const double kd = g.alphaCG * g.airDensity * std::numbers::pi * d * d / 24.0;
    const double ad = std::sqrt(72.0 * g.airViscosity / g.airDensity / d);
    const std::string f = "-" + num(kd) + "*(" + num(ad) + "+sqrt(v_w))^2*";
    const std::string n = std::to_string(k + 1);
    s << "group class" << n << " type " << n << "\n"
      << "variable fx" << n << " atom " << f << "v_wx\n"
      << "variable fy" << n << " atom " << f << "v_wy\n"
      << "variable fz" << n << " atom " << f << "v_wz\n"
      << "fix air" << n << " class" << n << " addforce v_fx" << n << " v_fy" << n << " v_fz" << n << "\n";
  }
  return s.str();
}


}  // namespace

ExportedDeck exportDrumDeck(Engine engine, const params::ParameterSet& set, const twin::DrumConditions& c,
                            const fs::path& folder) {
  const dem::DrumParameters p = twin::drumParameters(set, c);
  const dem::DrumScene scene = dem::buildDrum(p);  // validates, and places the particles as the twin does
  ExportedDeck d = startDeck(engine, folder, engine == Engine::Liggghts ? "drum_liggghts.in" : "drum_lammps.in", "drum.dump");
  d.particles = static_cast<std::int64_t>(scene.sim.particleCount());
  d.timeStep = c.timeStep;
  const std::int64_t nsettle = stepsOf(c.settleTime, c.timeStep), nspin = stepsOf(c.spinUp, c.timeStep),
                     nrec = stepsOf(c.record, c.timeStep);
  const std::int64_t nout = std::max<std::int64_t>(1, stepsOf(1.0 / c.fps, c.timeStep));
  d.steps = nsettle + nspin + nrec;
  d.dumpInterval = nout * c.timeStep;
  if (std::abs(d.dumpInterval * c.fps - 1.0) > 1e-6)
    addCaveat(d.caveats, "frames every " + formatFigure(d.dumpInterval, Precision::resolution(c.timeStep)) +
                             " s (a whole number of steps), not 1/" + formatFigure(c.fps, Precision::significant(4)) + " s");
  addCaveat(d.caveats, "settling runs the whole " + formatFigure(c.settleTime) +
                           " s; the twin stops earlier once the bed is at rest (the rotation is the same)");

  const int classes = static_cast<int>(set.particles.sizes.size());
  const AtomTypes types{classes};
  const bool lig = engine == Engine::Liggghts;
  const double R = c.radius, L = c.length;
  const DrumBox box = drumBox(c);
  writeParticleData(folder / "particles.data", scene.sim.snapshot(), set.particles, types, lig ? 2 : 0, box.lo, box.hi);
  d.files = {d.deck, "particles.data"};

  const double omega = c.rpm * std::numbers::pi / 30.0;
  const bool airTurns = set.drag.alphaCG > 0.0 && set.drag.frame == params::AirFrame::Drum;
  std::ostringstream s;
  s << "variable nsettle index " << nsettle << "   # steps settling with the walls still (" << num(c.settleTime) << " s)\n"
    << "variable nspin   index " << nspin << "   # steps of spin-up (" << num(c.spinUp) << " s)\n"
    << "variable nrec    index " << nrec << "   # steps recorded (" << num(c.record) << " s)\n"
    << "variable nout    index " << nout << "   # steps between dumped frames\n"
    << "variable dumpfile index " << d.dump << "\n"
    << "variable omega   equal " << num(omega) << "   # rad/s about +y (" << num(c.rpm) << " rpm)\n\n"
    << "units si\n"
    << (lig ? "atom_style granular\n" : "atom_style sphere\n") << "atom_modify map array\nboundary f f f\nnewton off\n"
    << (lig ? "communicate single vel yes\n" : "comm_modify vel yes\n") << "read_data particles.data\n"
    << "neighbor " << num(c.skin) << " bin\nneigh_modify delay 0 every 1 check yes\n"
    << "timestep " << num(c.timeStep) << "\n\n";

  const auto pairOf = [&](int i, int j) -> const dem::PairProperties& {
    if (j <= classes) return set.particleParticle;  // i <= j
    if (i <= classes) return j == types.wallType(0) ? set.wall : set.endWalls;
    return set.wall;
  };
  std::string wallShell, wallEnds;
  if (lig) {
    const LiggghtsContact contact = liggghtsContact(set.particles, types.total(2), pairOf, d.caveats);
    s << "# materials: types 1.." << classes << " particles (one per size class), " << types.wallType(0) << " shell, "
      << types.wallType(1) << " end plates\n"
      << contact.properties << "pair_style gran " << contact.model << "\npair_coeff * *\n";
    wallShell = contact.model;
  } else {
    s << "pair_style granular\n";
    for (int i = 1; i <= classes; ++i)
      for (int j = i; j <= classes; ++j)
        s << "pair_coeff " << i << " " << j << " "
          << lammpsContact(set.particles, set.particleParticle, "particle-particle", d.caveats) << "\n";
    wallShell = lammpsContact(set.particles, set.wall, "particle-shell", d.caveats);
    wallEnds = lammpsContact(set.particles, set.endWalls, "particle-end plates", d.caveats);
  }
  s << "fix gravity all gravity 9.81 vector 0.0 0.0 -1.0\nfix integrate all nve/sphere\n";
  if (set.drag.alphaCG > 0.0) s << "\n" << dragBlock(set, classes);
  s << "\nthermo_style custom step atoms ke cpu\nthermo " << std::max<std::int64_t>(1, stepsOf(0.1, c.timeStep))
    << "\nthermo_modify lost ignore norm no\n\n";

  const std::string sR = num(R), sL = num(L);
  if (lig) {
    dem::writeStl(folder / "shell.stl", shellMesh(R, L));
    dem::writeStl(folder / "front.stl", plateMesh(R, 0.0, true));
    dem::writeStl(folder / "back.stl", plateMesh(R, L, false));
    d.files.insert(d.files.end(), {"shell.stl", "front.stl", "back.stl"});
    const std::string shellT = std::to_string(types.wallType(0)), endT = std::to_string(types.wallType(1));
    s << "# ---- settle with the walls still ----\n"
      << "fix shell0 all mesh/surface file shell.stl type " << shellT << "\n"
      << "fix front0 all mesh/surface file front.stl type " << endT << "\n"
      << "fix back0  all mesh/surface file back.stl type " << endT << "\n"
      << "fix walls0 all wall/gran " << wallShell << " mesh n_meshes 3 meshes shell0 front0 back0\n"
      << "run ${nsettle}\n"
      << "unfix walls0\nunfix shell0\nunfix front0\nunfix back0\n\n"
      << "# ---- turn: the walls are surfaces of revolution, so their surface velocity omega x r turns them ----\n";
    const std::string turn = " surface_ang_vel origin 0.0 0.0 0.0 axis 0.0 1.0 0.0 omega ${omega}\n";
    s << "fix shell all mesh/surface file shell.stl type " << shellT << turn
      << "fix front all mesh/surface file front.stl type " << endT << turn
      << "fix back  all mesh/surface file back.stl type " << endT << turn
      << "fix walls all wall/gran " << wallShell << " mesh n_meshes 3 meshes shell front back\n";
  } else {
    s << "# ---- settle with the walls still ----\n"
      << "region shell0 cylinder y 0.0 0.0 " << sR << " 0.0 " << sL << " side in open 1 open 2 units box\n"
      << "region front0 plane 0.0 0.0 0.0 0.0 1.0 0.0 side in units box\n"
      << "region back0 plane 0.0 " << sL << " 0.0 0.0 -1.0 0.0 side in units box\n"
      << "fix wshell0 all wall/gran/region granular " << wallShell << " region shell0\n"
      << "fix wfront0 all wall/gran/region granular " << wallEnds << " region front0\n"
      << "fix wback0 all wall/gran/region granular " << wallEnds << " region back0\n"
      << "run ${nsettle}\n"
      << "unfix wshell0\nunfix wfront0\nunfix wback0\n\n"
      << "# ---- turn: region walls rotating about +y from now on ----\n"
      << "variable tstart equal $(time)\n"
      << "variable angle equal ${omega}*(time-${tstart})\n";
    const std::string rot = " rotate v_angle 0.0 0.0 0.0 0.0 1.0 0.0 units box\n";
    s << "region shell cylinder y 0.0 0.0 " << sR << " 0.0 " << sL << " side in open 1 open 2" << rot
      << "region front plane 0.0 0.0 0.0 0.0 1.0 0.0 side in" << rot
      << "region back plane 0.0 " << sL << " 0.0 0.0 -1.0 0.0 side in" << rot
      << "fix wshell all wall/gran/region granular " << wallShell << " region shell\n"
      << "fix wfront all wall/gran/region granular " << wallEnds << " region front\n"
      << "fix wback all wall/gran/region granular " << wallEnds << " region back\n";
  }
  if (airTurns) s << "variable Om equal ${omega}   # the air turns with the drum\n";
  s << "run ${nspin}\n\n"
    << "# ---- record ----\n"
    << (lig ? "reset_timestep 0\n"
            : "# the frames count from here: the walls' angle carries on from where it is across the reset\n"
              "variable theta0 equal $(v_angle)\nreset_timestep 0\nvariable tstart equal $(time)\n"
              "variable angle equal ${theta0}+${omega}*(time-${tstart})\n")
    << "dump frames all custom ${nout} ${dumpfile} id type x y z vx vy vz radius omegax omegay omegaz\n"
    << "dump_modify frames sort id\n"
    << "run ${nrec}\n"
    << "print \"PowderTwin drum deck done\"\n";

  const std::string exe = lig ? "liggghts" : "lmp";
  const std::string header = deckHeader(
      "Rotating drum: R " + sR + " m, L " + sL + " m, " + num(c.rpm) + " rpm, fill " + num(c.fill) + ", parameter set \"" +
          set.name + "\"",
      d, {exe + " -in " + d.deck, "mpirun -np 4 " + exe + " -in " + d.deck,
          exe + " -in " + d.deck + " -var nrec 200   (a short run)"});
  writeDeckFile(folder / d.deck, header + s.str());
  return d;
}

}  // namespace powdertwin::exchange

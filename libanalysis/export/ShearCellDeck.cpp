// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/ShearCellDeck.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "libanalysis/common/Figures.h"
#include "libanalysis/common/InputError.h"
#include "libdem/walls/MeshShapes.h"

namespace powdertwin::exchange {
namespace fs = std::filesystem;

namespace {

std::int64_t roundSteps(double x) { return std::max<std::int64_t>(1, std::llround(x)); }


// The trough as one mesh: floor annulus (rings of about 2 mm, normal up), inner wall (normals
// out), outer wall (normals in), in slices of about 3 mm, and the floor bars of the twin's scene.
dem::TriangleMesh troughMesh(const dem::ShearCellParameters& p, const dem::TriangleMesh& bars) {
  dem::TriangleMesh m;
  const int rings = std::max(1, static_cast<int>(std::lround((p.outerRadius - p.innerRadius) / 0.002)));
  for (int k = 0; k < rings; ++k) {
    const double a = p.innerRadius + (p.outerRadius - p.innerRadius) * k / rings;
    const double b = p.innerRadius + (p.outerRadius - p.innerRadius) * (k + 1) / rings;
    dem::addAnnulus(m, a, b, 0.0, p.segments, true);
  }
  const int slices = std::max(1, static_cast<int>(std::lround(p.wallHeight / 0.003)));
  for (int k = 0; k < slices; ++k) {
    const double z0 = p.wallHeight * k / slices, z1 = p.wallHeight * (k + 1) / slices;
    dem::addTube(m, p.innerRadius, z0, z1, p.segments, false);
    dem::addTube(m, p.outerRadius, z0, z1, p.segments, true);
  }
  for (const dem::Triangle& t : bars.triangles)
    m.triangles.push_back({bars.pose.toWorld(t.a), bars.pose.toWorld(t.b), bars.pose.toWorld(t.c)});
  return m;
}

// Reverses the trough until the shear stress is below 5 % of v_Tref (Pa), at most 0.3 s, then
// stops it (the twin's relieve).
constexpr const char* kRelieve = R"deck(# reverse the trough until the shear stress is relieved (below 5 % of Tref), then stop it
variable ph equal 0
variable om equal -${omega}
variable r loop ${nrelieve_max}
variable Tstop equal 0.05*abs(${Tref})
label relieve
run ${ns}
if "${tau} <= ${Tstop}" then "jump SELF relieved"
next r
jump SELF relieve
label relieved
variable r delete
variable om equal 0.0
)deck";

// Sets the servo to v_target (Pa) and waits at least nrelax_min samples, then until the mean of
// the last five samples of sigma is within 3 % of it, at most three times as long.
constexpr const char* kHoldLoad = R"deck(# the servo to the load target (Pa); wait until it holds it
variable Fset equal ${target}*${area}
variable r loop ${nrelax_max}
label hold
run ${ns}
variable e5 equal abs(${S5}-${target})/${target}
if "${r} >= ${nrelax_min} && ${e5} <= 0.03" then "jump SELF held"
next r
jump SELF hold
label held
variable r delete
)deck";

// Pre-shear at sigma_pre until the means of two successive windows of nwin samples differ by
// less than tol of their value (after npre_min windows), at most npre_max windows; then relieve.
constexpr const char* kPreshear = R"deck(# pre-shear at sigma_pre until the shear stress is steady, then relieve
variable ph equal 1
variable Fset equal ${sigma_pre}*${area}
variable om equal ${omega}
variable Tprev equal 1e30
variable w loop ${npre_max}
label pre
run ${nwinsteps}
variable Tnow equal ${TW}
variable drift equal abs(${Tnow}-${Tprev})/(abs(${Tnow})+1e-9)
if "${w} >= ${npre_min} && ${drift} <= ${tol}" then "jump SELF steady"
variable Tprev equal ${Tnow}
next w
jump SELF pre
label steady
variable w delete
print "pre-shear ${cyc}: tau ${Tnow} Pa, drift ${drift}"
variable Tref equal ${Tnow}
include relieve.lig
)deck";

// Lower the load to f sigma_pre and hold it, shear until the smoothed shear stress (mean of three
// samples) has fallen peak_drop below its peak for at least npeak_after samples (after at least
// nshear_min samples, at most nshear_max), relieve, reload to sigma_pre.
constexpr const char* kShear = R"deck(# shear to failure at f sigma_pre, then relieve and reload
variable ph equal 0
variable target equal ${f}*${sigma_pre}
include hold_load.lig
variable ph equal 2
variable om equal ${omega}
variable peak equal -1e30
variable since equal 0
variable s loop ${nshear_max}
label shear
run ${ns}
variable sm equal ${T3}
if "${sm} > ${peak}" then "variable peak equal ${sm}" "variable since equal 0" else "variable since equal $(v_since+1)"
variable Tfail equal (1-${drop})*${peak}
if "${s} >= ${nshear_min} && ${peak} > 0 && ${sm} < ${Tfail} && ${since} >= ${npeak_after}" then "jump SELF failed"
next s
jump SELF shear
label failed
variable s delete
print "shear ${cyc} at f = ${f}: peak tau ${peak} Pa"
variable Tref equal ${peak}
include relieve.lig
variable ph equal 0
variable target equal ${sigma_pre}
include hold_load.lig
)deck";

// The protocol's pieces for an engine: LAMMPS turns the trough through an angle integrated
// over the phases, so a speed change first carries the angle over (th0, ts).
std::string piece(const char* text, Engine engine) {
  if (engine == Engine::Liggghts) return text;
  std::string out, line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (line.rfind("variable om equal ", 0) == 0)
      out += "variable th0 equal $(v_theta)\nvariable ts equal $(time)\n";
    if (line.rfind("include ", 0) == 0 && line.size() > 4 && line.compare(line.size() - 4, 4, ".lig") == 0)
      line.replace(line.size() - 4, 4, ".lmp");
    out += line + "\n";
  }
  return out;
}

// LAMMPS' walls of spheres: overlapping spheres of the bar width on every floor bar (type
// barType, at the twin's angles) and on the lid (a plate of spheres above z = 0 in the lid's
// frame, its bars below), the lid parked where the twin parks it.
std::vector<WallSphere> sphereWalls(const dem::ShearCellParameters& p, double density, int barType, int lidType,
                                    double& lidComOffset, std::size_t& lidSpheres) {
  std::vector<WallSphere> w;
  const double r = 0.5 * p.barWidth;
  const auto bar = [&](int type, double angle, double rIn, double rOut, double z0, double z1, double lift) {
    for (double z = z0 + r; z <= z1 - r + 1e-12; z += r)
      for (double rho = rIn + r; rho <= rOut - r + 1e-12; rho += r)
        w.push_back({type, r, density, dem::Vec3(rho * std::cos(angle), rho * std::sin(angle), z + lift)});
  };
  for (int k = 0; k < p.floorBars; ++k) bar(barType, 2.0 * std::numbers::pi * k / p.floorBars, p.innerRadius, p.outerRadius, 0.0,
                                            std::max(p.barHeight, 2.0 * r), 0.0);
  const std::size_t first = w.size();
  const double park = p.wallHeight + 2.0 * p.barHeight;
  const double lidIn = p.innerRadius + p.lidClearance, lidOut = p.outerRadius - p.lidClearance;
  for (double x = -lidOut + r; x <= lidOut - r + 1e-12; x += r)
    for (double y = -lidOut + r; y <= lidOut - r + 1e-12; y += r) {
      const double rho = std::hypot(x, y);
      if (rho >= lidIn + r && rho <= lidOut - r) w.push_back({lidType, r, density, dem::Vec3(x, y, park + r)});
    }
  for (int k = 0; k < p.lidBars; ++k)
    bar(lidType, 2.0 * std::numbers::pi * (k + 0.5) / p.lidBars, lidIn, lidOut, -std::max(p.barHeight, 2.0 * r), 0.0, park);
  double zsum = 0.0;
  for (std::size_t k = first; k < w.size(); ++k) zsum += w[k].x.z() - park;
  lidSpheres = w.size() - first;
  lidComOffset = zsum / static_cast<double>(lidSpheres);
  return w;
}

}  // namespace

ExportedDeck exportShearCellDeck(Engine engine, const params::ParameterSet& set, const twin::ShearCellSetup& s,
                                 const fs::path& folder) {
  const dem::ShearCellParameters p = twin::shearCellParameters(set, s);
  const dem::ShearCellScene scene = dem::buildShearCell(p);  // validates, places the particles as the twin does
  const bool lig = engine == Engine::Liggghts;
  ExportedDeck d = startDeck(engine, folder, lig ? "shear_cell_liggghts.in" : "shear_cell_lammps.in", kShearRecordFile);
  d.particles = static_cast<std::int64_t>(scene.sim.particleCount());
  d.timeStep = s.timeStep;
  const double dt = s.timeStep;
  const std::int64_t ns = roundSteps(s.sampleInterval / dt);
  const double sample = ns * dt;
  const std::int64_t nwin = roundSteps(s.steadyWindow / sample);
  const std::int64_t nrelax = roundSteps(s.relaxation / sample);
  const std::int64_t nfr = static_cast<std::int64_t>(s.fractions.size());
  // The longest the protocol may take (every phase to its limit), as the twin's progress budget.
  d.steps = roundSteps((s.settleTime + s.consolidation + (nfr + 1) * (s.preshearMax + 0.3) +
                        nfr * (s.shearMax + 0.3 + 6.0 * s.relaxation)) / dt);
  d.dumpInterval = sample;
  if (lig) {
    addCaveat(d.caveats, "the lid's servo is LIGGGHTS' PI controller on the force (kp, ki below) where the twin's is "
                         "proportional; both hold the load within 3 % before a shear starts");
    addCaveat(d.caveats, "the trough floor and side walls are facets here (exact plane and cylinders in the twin)");
  } else {
    addCaveat(d.caveats, "LAMMPS has no moving triangle-mesh walls: the floor bars and the lid (plate and bars) are rigid "
                         "sets of overlapping spheres of the bar width, bumpy where the twin's are flat; the floor and the "
                         "side walls are rotating region walls");
    addCaveat(d.caveats, "the lid carries the load as a dead weight (fix addforce on a rigid body free only along z) with "
                         "a viscous drag that caps its speed at the servo's top speed under the full load, not a servo");
  }
  addCaveat(d.caveats, "steadiness of a pre-shear is checked after whole windows of " + formatFigure(static_cast<double>(nwin) * sample) +
                           " s (the twin checks after every sample)");

  const int classes = static_cast<int>(set.particles.sizes.size());
  const AtomTypes types{classes};
  const double rmax = 0.5 * std::max_element(set.particles.sizes.begin(), set.particles.sizes.end(),
                                             [](const auto& a, const auto& b) { return a.diameter < b.diameter; })
                                ->diameter;
  const double half = p.outerRadius + 0.004;
  const dem::Vec3 lo(-half, -half, -0.002), hi(half, half, p.wallHeight + 2.0 * p.barHeight + 0.01);
  double lidComOffset = 0.0;
  std::size_t lidSpheres = 0;
  const std::vector<WallSphere> walls =
      lig ? std::vector<WallSphere>{}
          : sphereWalls(p, set.particles.density, types.wallType(0), types.wallType(1), lidComOffset, lidSpheres);
  writeParticleData(folder / "particles.data", scene.sim.snapshot(), set.particles, types, 2, lo, hi, walls);
  const char* ext = lig ? ".lig" : ".lmp";
  writeDeckFile(folder / (std::string("relieve") + ext), piece(kRelieve, engine));
  writeDeckFile(folder / (std::string("hold_load") + ext), piece(kHoldLoad, engine));
  writeDeckFile(folder / (std::string("preshear") + ext), piece(kPreshear, engine));
  writeDeckFile(folder / (std::string("shear") + ext), piece(kShear, engine));
  d.files = {d.deck, "particles.data"};
  for (const char* f : {"relieve", "hold_load", "preshear", "shear"}) d.files.push_back(f + std::string(ext));
  if (lig) {
    const dem::TriangleMesh& bars = p.floorBars > 0 ? std::get<dem::TriangleMesh>(scene.sim.wall(scene.floorBars).geometry)
                                                    : dem::TriangleMesh{};
    dem::writeStl(folder / "trough.stl", troughMesh(p, bars));
    dem::TriangleMesh lid = std::get<dem::TriangleMesh>(scene.sim.wall(scene.lid).geometry);
    lid.pose = dem::MeshPose();  // in its own frame: plate at z = 0, bars below; the deck places it
    dem::writeStl(folder / "lid.stl", lid);
    d.files.insert(d.files.end(), {"trough.stl", "lid.stl"});
  }

  const auto pairOf = [&](int, int j) -> const dem::PairProperties& {
    return j <= classes ? set.particleParticle : set.wall;  // i <= j
  };
  LiggghtsContact contact;
  if (lig) contact = liggghtsContact(set.particles, types.total(2), pairOf, d.caveats);
  std::string fractions;
  for (double f : s.fractions) fractions += " " + num(f);
  const double area = dem::shearCellArea(p), arm = dem::shearCellTorqueArm(p);

  std::ostringstream o;
  o << "# ---- protocol (set with -var NAME VALUE) ----\n"
    << "variable sigma_pre    index " << num(s.sigmaPre) << "   # Pa\n"
    << "variable frac         index" << fractions << "   # shear loads, fractions of sigma_pre\n"
    << "variable omega        index " << num(s.shearSpeed) << "   # rad/s of the trough\n"
    << "variable ns           index " << ns << "   # steps per recorded sample (" << num(sample) << " s)\n"
    << "variable nwin         index " << nwin << "   # samples per steadiness window\n"
    << "variable npre_min     index " << std::max<std::int64_t>(2, roundSteps(s.preshearMin / (nwin * sample)))
    << "   # windows of pre-shear at least\n"
    << "variable npre_max     index " << std::max<std::int64_t>(2, roundSteps(s.preshearMax / (nwin * sample)))
    << "   # windows of pre-shear at most\n"
    << "variable tol          index " << num(s.steadyTolerance) << "   # steady: two windows differ by less\n"
    << "variable nshear_min   index " << roundSteps(s.shearMin / sample) << "   # samples of shear to failure at least\n"
    << "variable nshear_max   index " << roundSteps(s.shearMax / sample) << "   # samples of shear to failure at most\n"
    << "variable drop         index " << num(s.peakDrop) << "   # peak passed: tau this fraction below it\n"
    << "variable npeak_after  index " << roundSteps(0.05 / sample) << "   # ... for this many samples\n"
    << "variable nrelax_min   index " << nrelax << "   # samples at rest after a load change at least\n"
    << "variable nrelax_max   index " << 3 * nrelax << "\n"
    << "variable nrelieve_max index " << roundSteps(0.3 / sample) << "   # samples of reversal at most\n"
    << "variable nconsol_min  index " << roundSteps(0.05 / sample) << "\n"
    << "variable nconsol_max  index " << roundSteps(s.consolidation / sample) << "   # samples of consolidation at most\n"
    << "variable nsettle_max  index " << roundSteps(s.settleTime / sample) << "   # samples of settling at most\n"
    << "variable ekin         index " << num(p.settleEnergyPerParticle) << "   # J per particle: at rest\n"
    << "variable vmax         index " << num(p.servoSpeed) << "   # m/s, the servo's top speed\n"
    << "variable kp           index 2.0\nvariable ki           index 40.0\n"
    << "variable rawfile      index " << kShearRecordFile << "\n"
    << "variable nwinsteps    equal ${nwin}*${ns}\n"
    << "variable area         equal " << num(area) << "   # m^2, pi (ro^2 - ri^2)\n"
    << "variable arm          equal " << num(arm) << "   # m^3, 2 pi (ro^3 - ri^3) / 3: tau = T_z / arm\n\n";

  if (lig) {
    o<< "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\n"
    << "read_data particles.data\n"
    << "neighbor " << num(s.skin) << " bin\nneigh_modify delay 0 every 1 check yes\n"
    << "timestep " << num(dt) << "\n\n"
    << "# materials: types 1.." << classes << " particles (one per size class), " << types.wallType(0) << " trough, "
    << types.wallType(1) << " lid\n"
    << contact.properties << "pair_style gran " << contact.model << "\npair_coeff * *\n"
    << "fix gravity all gravity 9.81 vector 0.0 0.0 -1.0\nfix integrate all nve/sphere\n\n"
    << "# the trough turns at v_om about +z (redefined per phase)\n"
    << "variable om equal 0.0\n"
    << "fix trough all mesh/surface file trough.stl type " << types.wallType(0) << "\n"
    << "fix turn all move/mesh mesh trough rotate/variable origin 0.0 0.0 0.0 axis 0.0 0.0 1.0 omega v_om\n"
    << "fix walls all wall/gran " << contact.model << " mesh n_meshes 1 meshes trough\n\n"
    << "variable kepp equal ke/atoms\nthermo_style custom step atoms ke v_kepp cpu\nthermo 1000\n"
    << "thermo_modify lost ignore norm no\n\n"
    << "# ---- settle: the bed falls into the trough until it is at rest ----\n"
    << "variable k loop ${nsettle_max}\nlabel settle\nrun ${ns}\n"
    << "if \"${kepp} < ${ekin}\" then \"jump SELF settled\"\nnext k\njump SELF settle\nlabel settled\nvariable k delete\n\n"
    << "# ---- the lid: bar tips a tenth of a bar height above the highest particle, servo on ----\n"
    << "variable zplate equal bound(all,zmax)+" << num(rmax + 1.1 * p.barHeight) << "\n"
    << "variable z0 equal ${zplate}\n"
    << "variable Fset equal ${sigma_pre}*${area}\n"
    << "# the servo pushes along +z with a negative target (its anti-windup keeps the sign then)\n"
    << "variable Fcmd equal -v_Fset\n"
    << "unfix walls\n"
    << "fix lid all mesh/surface/stress/servo file lid.stl type " << types.wallType(1)
    << " move 0.0 0.0 ${z0} com 0.0 0.0 ${z0} ctrlPV force axis 0.0 0.0 1.0 target_val v_Fcmd vel_max ${vmax} kp ${kp} "
       "ki ${ki}\n"
    << "fix walls all wall/gran " << contact.model << " mesh n_meshes 2 meshes trough lid\n\n"
      << "variable Fx equal f_lid[1]\nvariable Fy equal f_lid[2]\nvariable Fz equal f_lid[3]\n"
      << "variable Tx equal f_lid[4]\nvariable Ty equal f_lid[5]\nvariable Tz equal f_lid[6]\n"
      << "variable zlid equal f_lid[12]\n";
  } else {
    const int K = classes, B = types.wallType(0), L = types.wallType(1);
    o << "units si\natom_style sphere\natom_modify map array\nboundary f f f\nnewton off\ncomm_modify vel yes\n"
      << "read_data particles.data\n"
      << "# types 1.." << K << " particles (one per size class), " << B << " spheres of the floor bars, " << L
      << " spheres of the lid\n"
      << "group bed type " << (K > 1 ? "<> 1 " + std::to_string(K) : std::string("1")) << "\n"
      << "group bars type " << B << "\ngroup lid type " << L << "\n"
      << "neighbor " << num(s.skin) << " bin\nneigh_modify delay 0 every 1 check yes exclude type " << B << " " << B
      << " exclude type " << L << " " << L << " exclude type " << B << " " << L << "\n"
      << "timestep " << num(dt) << "\n\npair_style granular\n";
    for (int i = 1; i <= L; ++i)
      for (int j = i; j <= L; ++j)
        o << "pair_coeff " << i << " " << j << " "
          << lammpsContact(set.particles, j <= K ? set.particleParticle : set.wall,
                           j <= K ? "particle-particle" : "particle-wall", d.caveats)
          << "\n";
    const std::string wall = lammpsContact(set.particles, set.wall, "particle-wall", d.caveats);
    const std::string rot = " rotate v_theta 0.0 0.0 0.0 0.0 0.0 1.0 units box\n";
    o << "fix gravity bed gravity 9.81 vector 0.0 0.0 -1.0\nfix integrate bed nve/sphere\n\n"
      << "# the trough turns through theta about +z at v_om (th0, ts carry the angle over a speed change)\n"
      << "variable om equal 0.0\nvariable th0 equal 0.0\nvariable ts equal 0.0\n"
      << "variable theta equal v_th0+v_om*(time-v_ts)\n"
      << "region floor plane 0.0 0.0 0.0 0.0 0.0 1.0 side in" << rot
      << "region inner cylinder z 0.0 0.0 " << num(p.innerRadius) << " 0.0 " << num(p.wallHeight) << " side out open 1 open 2"
      << rot << "region outer cylinder z 0.0 0.0 " << num(p.outerRadius) << " 0.0 " << num(p.wallHeight)
      << " side in open 1 open 2" << rot
      << "fix wfloor bed wall/gran/region granular " << wall << " region floor\n"
      << "fix winner bed wall/gran/region granular " << wall << " region inner\n"
      << "fix wouter bed wall/gran/region granular " << wall << " region outer\n"
      << "# the floor bars turn with the trough: displacement from where they started, velocity omega x r\n"
      << "fix bars0 bars store/state 0 x y\n"
      << "variable dxb atom f_bars0[1]*cos(v_theta)-f_bars0[2]*sin(v_theta)-f_bars0[1]\n"
      << "variable dyb atom f_bars0[1]*sin(v_theta)+f_bars0[2]*cos(v_theta)-f_bars0[2]\n"
      << "variable vxb atom -v_om*y\nvariable vyb atom v_om*x\nvariable zerob atom 0.0\n"
      << "fix turn bars move variable v_dxb v_dyb v_zerob v_vxb v_vyb v_zerob\n\n"
      << "compute kebed bed ke\nvariable kepp equal c_kebed/" << d.particles << "\n"
      << "thermo_style custom step atoms c_kebed v_kepp cpu\nthermo 1000\nthermo_modify lost ignore norm no\n\n"
      << "# ---- settle: the bed falls into the trough until it is at rest ----\n"
      << "variable k loop ${nsettle_max}\nlabel settle\nrun ${ns}\n"
      << "if \"${kepp} < ${ekin}\" then \"jump SELF settled\"\nnext k\njump SELF settle\nlabel settled\nvariable k delete\n\n"
      << "# ---- the lid: bar tips a tenth of a bar height above the highest particle; a rigid body free\n"
      << "# along z only, loaded by Fset (dead weight), its speed capped at vmax under the full load ----\n"
      << "variable zoff equal " << num(lidComOffset) << "   # the lid's centre of mass above its plate's underside\n"
      << "variable zlid equal xcm(lid,z)-v_zoff\n"
      << "variable zplate equal bound(bed,zmax)+" << num(rmax + 1.1 * p.barHeight) << "\n"
      << "variable dzlid equal ${zplate}-${zlid}\n"
      << "displace_atoms lid move 0.0 0.0 ${dzlid} units box\n"
      << "variable Fset equal ${sigma_pre}*${area}\n"
      << "variable fper equal -v_Fset/" << lidSpheres << "\n"
      << "fix load lid addforce 0.0 0.0 v_fper\n"
      << "fix damp lid viscous $(v_Fset/v_vmax/" << lidSpheres << ")   # N s/m per sphere\n"
      << "fix lidbody lid rigid single force * off off on torque * off off off\n\n"
      << "# the bed's push and torque on the lid: the lid's atoms' forces less the load and the drag\n"
      << "compute Fsum lid reduce sum fx fy fz\n"
      << "variable tq atom x*fy-y*fx\ncompute Tlid lid reduce sum v_tq\n"
      << "variable Fx equal c_Fsum[1]\nvariable Fy equal c_Fsum[2]\n"
      << "variable Fz equal c_Fsum[3]+v_Fset+$(v_Fset/v_vmax)*vcm(lid,z)\n"
      << "variable Tx equal 0.0\nvariable Ty equal 0.0\nvariable Tz equal c_Tlid\n";
  }
  o << "variable stp equal step\nvariable s0 equal ${stp}\nvariable t equal (step-${s0})*dt\n"
    << "variable sig equal v_Fz/${area}\nvariable tau equal v_Tz/${arm}\n";

  o << "variable ph equal 0\nvariable cyc equal 0\n"
    << "fix rec all print ${ns} \"${stp} ${t} ${Fx} ${Fy} ${Fz} ${Tx} ${Ty} ${Tz} ${zlid} ${ph} ${cyc}\" file ${rawfile} "
       "screen no title \"# step time Fx Fy Fz Tx Ty Tz zlid phase cycle\"\n"
    << "fix S5 all ave/time 1 1 ${ns} v_sig ave window 5\nvariable S5 equal f_S5\n"
    << "fix T3 all ave/time 1 1 ${ns} v_tau ave window 3\nvariable T3 equal f_T3\n"
    << "fix TW all ave/time 1 1 ${ns} v_tau ave window ${nwin}\nvariable TW equal f_TW\n"
    << (lig ? "thermo_style custom step atoms ke f_lid[3] f_lid[6] f_lid[12] cpu\n"
            : "thermo_style custom step atoms c_kebed v_Fz v_Tz v_zlid cpu\n")
    << "thermo_modify lost ignore norm no\n\n"
    << "# ---- consolidate: until the lid rests at the load (after 0.05 s at least) ----\n"
    << "variable vrest equal 0.02*${vmax}\nvariable k loop ${nconsol_max}\nvariable zprev equal ${zlid}\nlabel consol\nrun ${ns}\n"
    << "variable vlid equal abs(${zlid}-${zprev})/(${ns}*dt)\nvariable zprev equal ${zlid}\n"
    << "variable err equal abs(${sig}-${sigma_pre})/${sigma_pre}\n"
    << "if \"${k} >= ${nconsol_min} && ${vlid} < ${vrest} && ${err} < 0.05\" then \"jump SELF consolidated\"\n"
    << "next k\njump SELF consol\nlabel consolidated\nvariable k delete\n"
    << "print \"consolidated: lid at ${zlid} m, sigma ${sig} Pa\"\n\n"
    << "# ---- per load: pre-shear, shear to failure; then a last pre-shear ----\n"
    << "label cycle\nvariable cyc equal $(v_cyc+1)\ninclude preshear" << ext << "\nvariable f equal ${frac}\ninclude shear" << ext << "\n"
    << "next frac\njump SELF cycle\n"
    << "variable cyc equal $(v_cyc+1)\ninclude preshear" << ext << "\n"
    << "print \"PowderTwin shear cell deck done at step ${stp}\"\n";

  const std::string header = deckHeader(
      "Ring shear cell: ri " + num(p.innerRadius) + " m, ro " + num(p.outerRadius) + " m, sigma_pre " + num(s.sigmaPre) +
          " Pa, loads" + fractions + ", parameter set \"" + set.name + "\"",
      d, {std::string(lig ? "liggghts" : "lmp") + " -in " + d.deck,
          std::string("mpirun -np 4 ") + (lig ? "liggghts" : "lmp") + " -in " + d.deck,
          "the record " + std::string(kShearRecordFile) + ": powdertwin sim import " + kShearRecordFile +
              " --scene shear --export shear_export.txt"});
  writeDeckFile(folder / d.deck, header + o.str());
  return d;
}

}  // namespace powdertwin::exchange

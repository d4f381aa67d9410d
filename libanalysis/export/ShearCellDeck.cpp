#include "libanalysis/export/ShearCellDeck.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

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
// samples) has fallen peak_drop below its peak for at least npeak_after samples (at most
// nshear_max), relieve, reload to sigma_pre.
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
if "${peak} > 0 && ${sm} < ${Tfail} && ${since} >= ${npeak_after}" then "jump SELF failed"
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

}  // namespace

ExportedDeck exportShearCellDeck(Engine engine, const params::ParameterSet& set, const twin::ShearCellSetup& s,
                                 const fs::path& folder) {
  if (engine == Engine::Lammps)
    throw std::invalid_argument(
        "the shear cell cannot be exported to LAMMPS: its pair granular has no moving triangle-mesh walls, so the "
        "barred trough and the servo-driven barred lid have no counterpart (export it to liggghts)");
  const dem::ShearCellParameters p = twin::shearCellParameters(set, s);
  const dem::ShearCellScene scene = dem::buildShearCell(p);  // validates, places the particles as the twin does
  ExportedDeck d = startDeck(engine, folder, "shear_cell_liggghts.in", kShearRecordFile);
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
  addCaveat(d.caveats, "the lid's servo is LIGGGHTS' PI controller on the force (kp, ki below) where the twin's is "
                       "proportional; both hold the load within 3 % before a shear starts");
  addCaveat(d.caveats, "steadiness of a pre-shear is checked after whole windows of " + num(nwin * sample) +
                           " s (the twin checks after every sample)");
  addCaveat(d.caveats, "the trough floor and side walls are facets here (exact plane and cylinders in the twin)");

  const int classes = static_cast<int>(set.particles.sizes.size());
  const AtomTypes types{classes};
  const double rmax = 0.5 * std::max_element(set.particles.sizes.begin(), set.particles.sizes.end(),
                                             [](const auto& a, const auto& b) { return a.diameter < b.diameter; })
                                ->diameter;
  const double half = p.outerRadius + 0.004;
  writeParticleData(folder / "particles.data", scene.sim.snapshot(), set.particles, types, 2, dem::Vec3(-half, -half, -0.002),
                    dem::Vec3(half, half, p.wallHeight + 2.0 * p.barHeight + 0.01));
  const dem::TriangleMesh& bars = p.floorBars > 0 ? std::get<dem::TriangleMesh>(scene.sim.wall(scene.floorBars).geometry)
                                                  : dem::TriangleMesh{};
  dem::writeStl(folder / "trough.stl", troughMesh(p, bars));
  dem::TriangleMesh lid = std::get<dem::TriangleMesh>(scene.sim.wall(scene.lid).geometry);
  lid.pose = dem::MeshPose();  // in its own frame: plate at z = 0, bars below; the deck places it
  dem::writeStl(folder / "lid.stl", lid);
  writeDeckFile(folder / "relieve.lig", kRelieve);
  writeDeckFile(folder / "hold_load.lig", kHoldLoad);
  writeDeckFile(folder / "preshear.lig", kPreshear);
  writeDeckFile(folder / "shear.lig", kShear);
  d.files = {d.deck,        "particles.data", "trough.stl", "lid.stl",  "relieve.lig",
             "hold_load.lig", "preshear.lig",  "shear.lig"};

  const auto pairOf = [&](int, int j) -> const dem::PairProperties& {
    return j <= classes ? set.particleParticle : set.wall;  // i <= j
  };
  const LiggghtsContact contact = liggghtsContact(set.particles, types.total(2), pairOf, d.caveats);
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
    << "variable arm          equal " << num(arm) << "   # m^3, 2 pi (ro^3 - ri^3) / 3: tau = T_z / arm\n\n"
    << "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\n"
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
    << "variable stp equal step\nvariable s0 equal ${stp}\nvariable t equal (step-${s0})*dt\n"
    << "variable Fx equal f_lid[1]\nvariable Fy equal f_lid[2]\nvariable Fz equal f_lid[3]\n"
    << "variable Tx equal f_lid[4]\nvariable Ty equal f_lid[5]\nvariable Tz equal f_lid[6]\n"
    << "variable zlid equal f_lid[12]\nvariable sig equal f_lid[3]/${area}\nvariable tau equal f_lid[6]/${arm}\n"
    << "variable ph equal 0\nvariable cyc equal 0\n"
    << "fix rec all print ${ns} \"${stp} ${t} ${Fx} ${Fy} ${Fz} ${Tx} ${Ty} ${Tz} ${zlid} ${ph} ${cyc}\" file ${rawfile} "
       "screen no title \"# step time Fx Fy Fz Tx Ty Tz zlid phase cycle\"\n"
    << "fix S5 all ave/time 1 1 ${ns} v_sig ave window 5\nvariable S5 equal f_S5\n"
    << "fix T3 all ave/time 1 1 ${ns} v_tau ave window 3\nvariable T3 equal f_T3\n"
    << "fix TW all ave/time 1 1 ${ns} v_tau ave window ${nwin}\nvariable TW equal f_TW\n"
    << "thermo_style custom step atoms ke f_lid[3] f_lid[6] f_lid[12] cpu\n\n"
    << "# ---- consolidate: until the lid rests at the load (after 0.05 s at least) ----\n"
    << "variable vrest equal 0.02*${vmax}\nvariable k loop ${nconsol_max}\nvariable zprev equal ${zlid}\nlabel consol\nrun ${ns}\n"
    << "variable vlid equal abs(${zlid}-${zprev})/(${ns}*dt)\nvariable zprev equal ${zlid}\n"
    << "variable err equal abs(${sig}-${sigma_pre})/${sigma_pre}\n"
    << "if \"${k} >= ${nconsol_min} && ${vlid} < ${vrest} && ${err} < 0.05\" then \"jump SELF consolidated\"\n"
    << "next k\njump SELF consol\nlabel consolidated\nvariable k delete\n"
    << "print \"consolidated: lid at ${zlid} m, sigma ${sig} Pa\"\n\n"
    << "# ---- per load: pre-shear, shear to failure; then a last pre-shear ----\n"
    << "label cycle\nvariable cyc equal $(v_cyc+1)\ninclude preshear.lig\nvariable f equal ${frac}\ninclude shear.lig\n"
    << "next frac\njump SELF cycle\n"
    << "variable cyc equal $(v_cyc+1)\ninclude preshear.lig\n"
    << "print \"PowderTwin shear cell deck done at step ${stp}\"\n";

  const std::string header = deckHeader(
      "Ring shear cell: ri " + num(p.innerRadius) + " m, ro " + num(p.outerRadius) + " m, sigma_pre " + num(s.sigmaPre) +
          " Pa, loads" + fractions + ", parameter set \"" + set.name + "\"",
      d, {"liggghts -in " + d.deck, "mpirun -np 4 liggghts -in " + d.deck,
          "the record " + std::string(kShearRecordFile) + ": powdertwin sim import " + kShearRecordFile +
              " --scene shear --export shear_export.txt"});
  writeDeckFile(folder / d.deck, header + o.str());
  return d;
}

}  // namespace powdertwin::exchange

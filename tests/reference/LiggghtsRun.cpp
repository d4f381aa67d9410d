// SPDX-License-Identifier: Apache-2.0
#include "tests/reference/LiggghtsRun.h"

#include "libanalysis/export/EngineDump.h"
#include "libanalysis/export/EngineRun.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace powdertwin::reference {
namespace fs = std::filesystem;

fs::path liggghtsExecutable() { return exchange::engineExecutable(exchange::Engine::Liggghts); }

namespace {
struct P3 {
  double x, y, z;
};

void facet(std::ostream& out, P3 a, P3 b, P3 c) {
  const P3 u{b.x - a.x, b.y - a.y, b.z - a.z};
  const P3 v{c.x - a.x, c.y - a.y, c.z - a.z};
  P3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
  const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  n = {n.x / len, n.y / len, n.z / len};
  char line[256];
  std::snprintf(line, sizeof line, "facet normal %.9e %.9e %.9e\n outer loop\n", n.x, n.y, n.z);
  out << line;
  for (const P3& p : {a, b, c}) {
    std::snprintf(line, sizeof line, "  vertex %.12e %.12e %.12e\n", p.x, p.y, p.z);
    out << line;
  }
  out << " endloop\nendfacet\n";
}
}  // namespace

void writeDrumMeshes(const fs::path& folder, double radius, double length, int facets) {
  // Axial segments of about 6 mm keep the triangles well shaped.
  const int axial = std::max(1, static_cast<int>(std::lround(length / 0.006)));
  {
    std::ofstream out(folder / "cyl.stl");
    out << "solid cylinder\n";
    for (int k = 0; k < axial; ++k) {
      const double y0 = length * k / axial, y1 = length * (k + 1) / axial;
      for (int j = 0; j < facets; ++j) {
        const double t0 = 2 * std::numbers::pi * j / facets, t1 = 2 * std::numbers::pi * (j + 1) / facets;
        const P3 a{radius * std::cos(t0), y0, radius * std::sin(t0)};
        const P3 b{radius * std::cos(t1), y0, radius * std::sin(t1)};
        const P3 c{radius * std::cos(t1), y1, radius * std::sin(t1)};
        const P3 d{radius * std::cos(t0), y1, radius * std::sin(t0)};
        facet(out, a, b, c);  // this winding points the normal at the axis
        facet(out, a, c, d);
      }
    }
    out << "endsolid cylinder\n";
  }
  std::ofstream out(folder / "plate.stl");
  const double h = radius + 0.0012;
  out << "solid plate\n";
  facet(out, {-h, 0, -h}, {h, 0, h}, {h, 0, -h});  // normal +y
  facet(out, {-h, 0, -h}, {-h, 0, h}, {h, 0, h});
  out << "endsolid plate\n";
}

void writeSphereData(const fs::path& file, const std::vector<DataSphere>& spheres, int types, double half) {
  std::ofstream out(file);
  char line[512];
  out << "LIGGGHTS data file of a cross-check\n\n" << spheres.size() << " atoms\n" << types << " atom types\n\n";
  for (const char* axis : {"x", "y", "z"}) {
    std::snprintf(line, sizeof line, "%.6e %.6e %slo %shi\n", -half, half, axis, axis);
    out << line;
  }
  out << "\nAtoms\n\n";
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const DataSphere& s = spheres[i];
    std::snprintf(line, sizeof line, "%zu %d %.17g %.17g %.17g %.17g %.17g\n", i + 1, s.type, 2 * s.radius, s.density,
                  s.x.x(), s.x.y(), s.x.z());
    out << line;
  }
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const DataSphere& s = spheres[i];
    std::snprintf(line, sizeof line, "%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", i + 1, s.v.x(), s.v.y(), s.v.z(),
                  s.w.x(), s.w.y(), s.w.z());
    out << line;
  }
}

void runLiggghts(const fs::path& folder, const fs::path& deck, const std::map<std::string, std::string>& vars) {
  exchange::EngineLaunch launch;
  launch.engine = exchange::Engine::Liggghts;
  launch.folder = folder;
  launch.deck = deck.string();
  launch.vars.assign(vars.begin(), vars.end());
  try {
    exchange::runEngine(launch);
  } catch (const exchange::EngineError& e) {
    throw std::runtime_error(e.what());
  }
}

void writeDataFile(const fs::path& file, const DumpFrame& frame, double radius, double length, double density) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  const double pad = 0.0015;  // the decks' box: the drum and 1.5 mm around it
  char line[512];
  std::snprintf(line, sizeof line,
                "drum bed, step %ld\n\n%zu atoms\n3 atom types\n\n%.9g %.9g xlo xhi\n%.9g %.9g ylo yhi\n"
                "%.9g %.9g zlo zhi\n\nAtoms\n\n",
                frame.step, frame.atoms.size(), -(radius + pad), radius + pad, -pad, length + pad, -(radius + pad),
                radius + pad);
  out << line;
  // The dump's own digits carry over unchanged (%.17g of the values read back from them).
  for (const DumpAtom& a : frame.atoms) {
    std::snprintf(line, sizeof line, "%ld 1 %.17g %.17g %.17g %.17g %.17g\n", a.id, 2.0 * a.radius, density, a.x,
                  a.y, a.z);
    out << line;
  }
  out << "\nVelocities\n\n";
  for (const DumpAtom& a : frame.atoms) {
    std::snprintf(line, sizeof line, "%ld %.17g %.17g %.17g %.17g %.17g %.17g\n", a.id, a.vx, a.vy, a.vz, a.wx,
                  a.wy, a.wz);
    out << line;
  }
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

std::vector<DumpFrame> readDump(const fs::path& file) {
  std::vector<DumpFrame> frames;
  exchange::readEngineDump(file, [&](const exchange::DumpSnapshot& snap) {
    DumpFrame frame;
    frame.step = static_cast<long>(snap.step);
    for (const exchange::DumpAtom& a : snap.atoms)
      frame.atoms.push_back({static_cast<long>(a.id), a.type, a.x, a.y, a.z, a.vx, a.vy, a.vz, a.wx, a.wy, a.wz, a.radius});
    std::sort(frame.atoms.begin(), frame.atoms.end(), [](const DumpAtom& l, const DumpAtom& r) { return l.id < r.id; });
    frames.push_back(std::move(frame));
  });
  return frames;
}

}  // namespace powdertwin::reference

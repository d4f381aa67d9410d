// SPDX-License-Identifier: Apache-2.0
#include "libdem/io/TrajectoryReader.h"

#include <hdf5.h>

#include <cstdio>

#include "libdem/core/Errors.h"

namespace powdertwin::dem {

namespace {

// Closes an HDF5 object when it goes out of scope.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

std::vector<double> readDoubles(hid_t loc, const char* name, std::size_t expected, const std::string& file) {
  if (H5Lexists(loc, name, H5P_DEFAULT) <= 0) throw FileFormatError(file + ": the trajectory lacks '" + name + "'");
  const Handle set{H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw FileFormatError(file + ": cannot open '" + name + "'");
  const Handle space{H5Dget_space(set.id), H5Sclose};
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  if (n < 0 || (expected > 0 && static_cast<std::size_t>(n) != expected))
    throw FileFormatError(file + ": '" + name + "' holds " + std::to_string(n) + " values, expected " + std::to_string(expected));
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n > 0 && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw FileFormatError(file + ": cannot read '" + name + "'");
  return v;
}

std::string readStringAttribute(hid_t loc, const char* name) {
  if (H5Aexists(loc, name) <= 0) return "";
  const Handle a{H5Aopen(loc, name, H5P_DEFAULT), H5Aclose};
  const Handle type{H5Aget_type(a.id), H5Tclose};
  const std::size_t size = H5Tget_size(type.id);
  std::string s(size, '\0');
  if (H5Aread(a.id, type.id, s.data()) < 0) return "";
  if (const auto end = s.find('\0'); end != std::string::npos) s.resize(end);
  return s;
}

double readDoubleAttribute(hid_t loc, const char* name) {
  double v = 0.0;
  if (H5Aexists(loc, name) <= 0) return v;
  const Handle a{H5Aopen(loc, name, H5P_DEFAULT), H5Aclose};
  H5Aread(a.id, H5T_NATIVE_DOUBLE, &v);
  return v;
}

}  // namespace

TrajectoryPositions readTrajectoryPositions(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileFormatError(file + ": no such file");
  if (H5Fis_hdf5(file.c_str()) <= 0) throw FileFormatError(file + ": not an HDF5 trajectory");
  // Errors are reported here, not printed by the library.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw FileFormatError(file + ": cannot open the trajectory");
  TrajectoryPositions t;
  t.parameters = readStringAttribute(f.id, "parameters");
  if (H5Lexists(f.id, "particles", H5P_DEFAULT) <= 0 || H5Lexists(f.id, "frames", H5P_DEFAULT) <= 0)
    throw FileFormatError(file + ": not a PowderTwin trajectory (no /particles and /frames)");
  {
    const Handle parts{H5Gopen2(f.id, "particles", H5P_DEFAULT), H5Gclose};
    t.radius = readDoubles(parts.id, "radius", 0, file);
  }
  const std::size_t n = t.radius.size();
  const Handle frames{H5Gopen2(f.id, "frames", H5P_DEFAULT), H5Gclose};
  H5G_info_t info{};
  if (H5Gget_info(frames.id, &info) < 0) throw FileFormatError(file + ": cannot list the frames");
  const hsize_t count = info.nlinks;
  for (hsize_t k = 0; k < count; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "%06llu", static_cast<unsigned long long>(k));
    if (H5Lexists(frames.id, name, H5P_DEFAULT) <= 0) throw FileFormatError(file + ": frame " + name + " is missing");
    const Handle g{H5Gopen2(frames.id, name, H5P_DEFAULT), H5Gclose};
    const std::vector<double> x = readDoubles(g.id, "position", 3 * n, file);
    std::vector<Vec3> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    t.position.push_back(std::move(p));
    t.time.push_back(readDoubleAttribute(g.id, "time"));
  }
  if (t.position.empty()) throw FileFormatError(file + ": the trajectory holds no frame");
  return t;
}

}  // namespace powdertwin::dem

// SPDX-License-Identifier: Apache-2.0
#include "libdem/io/Trajectory.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "libdem/sim/FrameRecording.h"
#include "powdertwin/Version.h"

namespace powdertwin::dem {

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}

void writeArray(hid_t loc, const char* name, const double* data, std::vector<hsize_t> dims) {
  const hid_t space = checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "create dataspace");
  const hid_t set = checked(H5Dcreate2(loc, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                            std::string("create dataset ") + name);
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), std::string("write ") + name);
  H5Dclose(set);
  H5Sclose(space);
}

void writeInts(hid_t loc, const char* name, const std::vector<std::int64_t>& v) {
  const hsize_t n = v.size();
  const hid_t space = checked(H5Screate_simple(1, &n, nullptr), "create dataspace");
  const hid_t set = checked(H5Dcreate2(loc, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                            std::string("create dataset ") + name);
  check(H5Dwrite(set, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), std::string("write ") + name);
  H5Dclose(set);
  H5Sclose(space);
}

void attrDouble(hid_t loc, const char* name, double v) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = checked(H5Acreate2(loc, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), "create attribute");
  check(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), "write attribute");
  H5Aclose(a);
  H5Sclose(space);
}

void attrInt(hid_t loc, const char* name, std::int64_t v) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = checked(H5Acreate2(loc, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT), "create attribute");
  check(H5Awrite(a, H5T_NATIVE_INT64, &v), "write attribute");
  H5Aclose(a);
  H5Sclose(space);
}

void attrString(hid_t loc, const char* name, const std::string& v) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, v.empty() ? 1 : v.size());
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = checked(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), "create attribute");
  const std::string padded = v.empty() ? std::string(1, '\0') : v;
  check(H5Awrite(a, type, padded.data()), "write attribute");
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) out[3 * i + static_cast<std::size_t>(k)] = v[i][k];
  return out;
}

std::string frameName(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06zu", k);
  return buf;
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& path, const TrajectoryInfo& info, const Snapshot& first)
    : particles_(first.position.size()), walls_(first.walls.size()) {
  file_ = checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                  "create '" + path.string() + "'");
  const auto f = static_cast<hid_t>(file_);
  attrString(f, "program", kProgramName);
  attrString(f, "version", kVersion);
  attrInt(f, "seed", static_cast<std::int64_t>(info.seed));
  attrDouble(f, "time_step", info.timeStep);
  attrString(f, "parameters", info.parameters);
  const hid_t parts = checked(H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group");
  std::vector<std::int64_t> ids(particles_);
  for (std::size_t i = 0; i < particles_; ++i) ids[i] = static_cast<std::int64_t>(i);
  writeInts(parts, "id", ids);
  writeArray(parts, "radius", first.radius.data(), {particles_});
  H5Gclose(parts);
  H5Gclose(checked(H5Gcreate2(f, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group"));
  const hid_t walls = checked(H5Gcreate2(f, "walls", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group");
  std::string names;
  for (const auto& n : info.wallNames) names += n + "\n";
  attrString(walls, "names", names);
  H5Gclose(walls);
}

void TrajectoryWriter::writeFrame(const Snapshot& s) {
  if (file_ < 0) throw std::logic_error("trajectory already closed");
  if (s.position.size() != particles_) throw std::logic_error("trajectory frame with a different particle count");
  const auto f = static_cast<hid_t>(file_);
  const std::string name = "frames/" + frameName(times_.size());
  const hid_t g = checked(H5Gcreate2(f, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + name);
  attrDouble(g, "time", s.time);
  attrInt(g, "step", s.step);
  writeArray(g, "position", flatten(s.position).data(), {particles_, 3});
  writeArray(g, "velocity", flatten(s.velocity).data(), {particles_, 3});
  writeArray(g, "angular_velocity", flatten(s.angularVelocity).data(), {particles_, 3});
  H5Gclose(g);
  times_.push_back(s.time);
  for (std::size_t w = 0; w < walls_; ++w)
    for (int k = 0; k < 3; ++k) {
      wallForce_.push_back(w < s.walls.size() ? s.walls[w].force[k] : 0.0);
      wallTorque_.push_back(w < s.walls.size() ? s.walls[w].torque[k] : 0.0);
    }
}

void TrajectoryWriter::close() {
  if (file_ < 0) return;
  const auto f = static_cast<hid_t>(file_);
  const hid_t walls = checked(H5Gopen2(f, "walls", H5P_DEFAULT), "open walls");
  writeArray(walls, "time", times_.data(), {times_.size()});
  writeArray(walls, "force", wallForce_.data(), {times_.size(), walls_, 3});
  writeArray(walls, "torque", wallTorque_.data(), {times_.size(), walls_, 3});
  H5Gclose(walls);
  const herr_t st = H5Fclose(f);
  file_ = -1;
  check(st, "close the trajectory file");
}

TrajectoryWriter::~TrajectoryWriter() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

TrajectoryInfo trajectoryInfo(const Simulation& sim, std::string parameters, std::uint64_t seed) {
  TrajectoryInfo info;
  info.parameters = std::move(parameters);
  info.seed = seed;
  info.timeStep = sim.timeStep();
  for (int w = 0; w < sim.wallCount(); ++w) info.wallNames.push_back(sim.wall(w).name);
  return info;
}

RunResult recordTrajectory(Simulation& sim, TrajectoryWriter& writer, std::int64_t steps, std::int64_t frameSteps,
                           const RunControl& control) {
  return runFrames(sim, steps, frameSteps, control, [&](const Snapshot& s) { writer.writeFrame(s); });
}

std::string trajectoryXdmf(const std::string& h5, std::size_t n, const std::vector<double>& times) {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const auto item = [&](const std::string& path, bool vector) {
    std::ostringstream s;
    s << "<DataItem Dimensions=\"" << n << (vector ? " 3" : "") << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
      << h5 << ":" << path << "</DataItem>";
    return s.str();
  };
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string fr = "/frames/" + frameName(k);
    x << "   <Grid Name=\"frame_" << frameName(k) << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << times[k] << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
      << "    <Geometry GeometryType=\"XYZ\">" << item(fr + "/position", true) << "</Geometry>\n"
      << "    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">" << item("/particles/radius", false)
      << "</Attribute>\n"
      << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">" << item(fr + "/velocity", true)
      << "</Attribute>\n"
      << "    <Attribute Name=\"angular_velocity\" AttributeType=\"Vector\" Center=\"Node\">"
      << item(fr + "/angular_velocity", true) << "</Attribute>\n"
      << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace powdertwin::dem

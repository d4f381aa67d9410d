// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/export/EngineDump.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <istream>
#include <map>
#include <memory>
#include <streambuf>

#include <zlib.h>
#include <sstream>

#include "libanalysis/common/InputError.h"

namespace powdertwin::exchange {

namespace {

class LineReader {
 public:
  LineReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::string need(const char* what) {
    std::string line;
    if (!next(line)) fail(line_ + 1, std::string("the dump ends where ") + what + " was expected (truncated?)");
    return line;
  }
  [[noreturn]] void fail(std::size_t line, const std::string& what) const { throw InputError(source_, line, 0, what); }
  std::size_t line() const { return line_; }

 private:
  std::istream& in_;
  std::string source_;
  std::size_t line_ = 0;
};

bool number(const std::string& token, double& out) {
  const char* b = token.data();
  const char* e = b + token.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e && std::isfinite(out);
}

// A whole number from lo to hi. A value outside what the integer it becomes can hold is no
// engine's, and converting it would be undefined behaviour (fuzzing found the step, then the type).
bool wholeIn(double v, double lo, double hi) { return v >= lo && v <= hi && v == std::floor(v); }

std::size_t parse(std::istream& in, const std::string& source, const std::function<void(const DumpSnapshot&)>& on) {
  LineReader r(in, source);
  std::size_t count = 0;
  std::string line;
  DumpSnapshot snap;
  while (r.next(line)) {
    if (line.empty()) continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0)
      r.fail(r.line(), "expected \"ITEM: TIMESTEP\" at the start of a snapshot, found \"" + line.substr(0, 40) + "\"");
    double step = 0;
    std::string s = r.need("the time step");
    if (!number(s, step) || !wholeIn(step, 0, 9.2e18))
      r.fail(r.line(), "the time step is not a step count: \"" + s + "\"");
    snap.step = static_cast<std::int64_t>(step);
    if (r.need("ITEM: NUMBER OF ATOMS").rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
      r.fail(r.line(), "expected \"ITEM: NUMBER OF ATOMS\"");
    s = r.need("the atom count");
    double n = 0;
    if (!number(s, n) || !wholeIn(n, 0, 2e9)) r.fail(r.line(), "the atom count is not a count: \"" + s + "\"");
    if (r.need("ITEM: BOX BOUNDS").rfind("ITEM: BOX BOUNDS", 0) != 0) r.fail(r.line(), "expected \"ITEM: BOX BOUNDS\"");
    for (int d = 0; d < 3; ++d) {
      std::istringstream bs(r.need("a box bounds line"));
      std::string lo, hi;
      if (!(bs >> lo >> hi) || !number(lo, snap.box[d][0]) || !number(hi, snap.box[d][1]))
        r.fail(r.line(), "a box bounds line needs two numbers (low high)");
    }
    const std::string header = r.need("ITEM: ATOMS");
    if (header.rfind("ITEM: ATOMS", 0) != 0) r.fail(r.line(), "expected \"ITEM: ATOMS <columns>\"");
    std::map<std::string, int> col;
    {
      std::istringstream hs(header.substr(11));
      std::string name;
      for (int i = 0; hs >> name; ++i)
        if (!col.emplace(name, i).second) r.fail(r.line(), "the ATOMS header names the column \"" + name + "\" twice");
    }
    for (const char* need : {"x", "y", "z", "radius"})
      if (!col.count(need)) r.fail(r.line(), std::string("the ATOMS header has no column \"") + need + "\"");
    const auto at = [&](const char* name) { return col.count(name) ? col[name] : -1; };
    const int cid = at("id"), ctype = at("type"), cx = at("x"), cy = at("y"), cz = at("z"), cr = at("radius");
    const int cvx = at("vx"), cvy = at("vy"), cvz = at("vz");
    const int cwx = at("omegax"), cwy = at("omegay"), cwz = at("omegaz");
    snap.hasVelocity = cvx >= 0 && cvy >= 0 && cvz >= 0;
    snap.hasAngularVelocity = cwx >= 0 && cwy >= 0 && cwz >= 0;
    const std::size_t columns = col.size();
    // The count is the file's claim: memory follows the atom lines that are there (a truncated or
    // damaged count of 8e8 asked for 64 GB at once; found by fuzzing).
    const auto atoms = static_cast<std::size_t>(n);
    snap.atoms.clear();
    snap.atoms.reserve(std::min<std::size_t>(atoms, std::size_t(1) << 16));
    std::vector<double> v(columns);
    for (std::size_t i = 0; i < atoms; ++i) {
      std::istringstream ls(r.need("an atom line"));
      std::string token;
      for (std::size_t c = 0; c < columns; ++c) {
        if (!(ls >> token))
          r.fail(r.line(), "an atom line has " + std::to_string(c) + " values, the header names " + std::to_string(columns));
        if (!number(token, v[c])) r.fail(r.line(), "column " + std::to_string(c + 1) + " is not a number: \"" + token + "\"");
      }
      DumpAtom& a = snap.atoms.emplace_back();
      if (cid >= 0 && !wholeIn(v[static_cast<std::size_t>(cid)], 0, 9.2e18))
        r.fail(r.line(), "the atom id (column " + std::to_string(cid + 1) + ") is not a whole number from 0 to 9.2e18");
      if (ctype >= 0 && !wholeIn(v[static_cast<std::size_t>(ctype)], 1, 2147483647.0))
        r.fail(r.line(), "the atom type (column " + std::to_string(ctype + 1) + ") is not a whole number from 1 to 2147483647");
      a.id = cid >= 0 ? static_cast<std::int64_t>(v[static_cast<std::size_t>(cid)]) : static_cast<std::int64_t>(i + 1);
      a.type = ctype >= 0 ? static_cast<int>(v[static_cast<std::size_t>(ctype)]) : 1;
      a.x = v[static_cast<std::size_t>(cx)];
      a.y = v[static_cast<std::size_t>(cy)];
      a.z = v[static_cast<std::size_t>(cz)];
      a.radius = v[static_cast<std::size_t>(cr)];
      if (!(a.radius > 0)) r.fail(r.line(), "the radius must be positive");
      if (snap.hasVelocity) {
        a.vx = v[static_cast<std::size_t>(cvx)];
        a.vy = v[static_cast<std::size_t>(cvy)];
        a.vz = v[static_cast<std::size_t>(cvz)];
      }
      if (snap.hasAngularVelocity) {
        a.wx = v[static_cast<std::size_t>(cwx)];
        a.wy = v[static_cast<std::size_t>(cwy)];
        a.wz = v[static_cast<std::size_t>(cwz)];
      }
    }
    on(snap);
    ++count;
  }
  if (count == 0) throw InputError(source, "no snapshot in the dump (an empty file?)");
  return count;
}

}  // namespace

namespace {
// A read-only stream buffer over a gzip file (zlib reads plain files through it too).
class GzBuffer : public std::streambuf {
 public:
  explicit GzBuffer(const std::filesystem::path& file) : gz_(gzopen(file.c_str(), "rb")) {}
  ~GzBuffer() override {
    if (gz_) gzclose(gz_);
  }
  GzBuffer(const GzBuffer&) = delete;
  GzBuffer& operator=(const GzBuffer&) = delete;
  bool ok() const { return gz_ != nullptr; }
  bool failed() const { return failed_; }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    const int n = gzread(gz_, buffer_, sizeof buffer_);
    if (n < 0) failed_ = true;
    if (n <= 0) return traits_type::eof();
    setg(buffer_, buffer_, buffer_ + n);
    return traits_type::to_int_type(*gptr());
  }

 private:
  gzFile gz_;
  bool failed_ = false;
  char buffer_[1 << 16];
};
}  // namespace

std::size_t readEngineDump(const std::filesystem::path& file, const std::function<void(const DumpSnapshot&)>& on) {
  if (file.extension() == ".gz") {
    auto buffer = std::make_unique<GzBuffer>(file);
    if (!buffer->ok()) throw InputError(file.string(), "cannot open the dump file");
    std::istream in(buffer.get());
    try {
      const std::size_t n = parse(in, file.string(), on);
      if (buffer->failed()) throw InputError(file.string(), "the gzip stream is corrupt or truncated");
      return n;
    } catch (const InputError&) {
      if (buffer->failed()) throw InputError(file.string(), "the gzip stream is corrupt or truncated");
      throw;
    }
  }
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open the dump file");
  return parse(in, file.string(), on);
}

void writeEngineDumpSnapshot(std::ostream& out, const dem::Snapshot& s, const dem::Vec3& lo, const dem::Vec3& hi) {
  char line[400];
  out << "ITEM: TIMESTEP\n" << s.step << "\nITEM: NUMBER OF ATOMS\n" << s.position.size() << "\nITEM: BOX BOUNDS ff ff ff\n";
  for (int d = 0; d < 3; ++d) {
    std::snprintf(line, sizeof line, "%.9g %.9g\n", lo[d], hi[d]);
    out << line;
  }
  out << "ITEM: ATOMS id type x y z vx vy vz radius omegax omegay omegaz\n";
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    const dem::Vec3 &x = s.position[i], &v = s.velocity[i], &w = s.angularVelocity[i];
    std::snprintf(line, sizeof line, "%zu 1 %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", i + 1, x.x(), x.y(), x.z(),
                  v.x(), v.y(), v.z(), s.radius[i], w.x(), w.y(), w.z());
    out << line;
  }
}

std::size_t parseEngineDump(const std::string& text, const std::string& source,
                            const std::function<void(const DumpSnapshot&)>& on) {
  std::istringstream in(text);
  return parse(in, source, on);
}

}  // namespace powdertwin::exchange

// SPDX-License-Identifier: Apache-2.0
// Every way an STL file can be unusable is refused with a message that names the file, the place
// (line and column, or byte) and what was expected: the messages themselves are checked.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "libdem/core/Errors.h"
#include "libdem/walls/TriangleMesh.h"

using namespace powdertwin::dem;

namespace {

std::string messageOf(const std::string& bytes) {
  try {
    parseStl(bytes, "mantle.stl");
  } catch (const FileFormatError& e) {
    return e.what();
  }
  return "accepted";
}

const std::string kFacet = "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
                           "      vertex 0 1 0\n    endloop\n  endfacet\n";

// A binary STL of n facets (the header says `declared`), the first vertex of facet `bad` set to x.
std::string binary(std::uint32_t declared, std::uint32_t n, std::uint32_t bad = 0, float x = 0.0F) {
  std::string b(80, ' ');
  b.append(reinterpret_cast<const char*>(&declared), 4);
  for (std::uint32_t i = 0; i < n; ++i) {
    float v[12] = {0, 0, 1, i == bad ? x : 0.0F, 0, 0, 1, 0, 0, 0, 1, 0};
    b.append(reinterpret_cast<const char*>(v), sizeof v);
    b.append(2, '\0');
  }
  return b;
}

}  // namespace

TEST(StlMessages, AsciiFilesNameLineColumnAndWhatWasExpected) {
  EXPECT_EQ(messageOf("solid s\n" + kFacet + "endsolid s\n"), "accepted");
  EXPECT_EQ(messageOf("solid s\n  facet normal 0 0 1\n    outer loop\n      vertex 0 zero 0\n"),
            "mantle.stl:4:7: expected three numbers after 'vertex', found '0 zero 0'");
  EXPECT_EQ(messageOf("solid s\n  facet normal 0 0 1\n      vertex 0 0 nan\r\n"),
            "mantle.stl:3:7: expected three numbers after 'vertex', found '0 0 nan'");
  EXPECT_EQ(messageOf("solid s\n  vertex 0 0 0\n"), "mantle.stl:2:3: 'vertex' outside a facet");
  EXPECT_EQ(messageOf("solid s\n  facet normal 0 0 1\n      vertex 0 0 0\n  endfacet\n"),
            "mantle.stl:4:3: facet has 1 vertices, expected 3");
  EXPECT_EQ(messageOf("solid s\n  facet normal 0 0 1\n  facet normal 0 0 1\n"),
            "mantle.stl:3:3: 'facet' inside a facet (missing 'endfacet')");
  EXPECT_EQ(messageOf("solid s\n" + kFacet.substr(0, 60)), "mantle.stl:5: file ends inside a facet (truncated?)");
  EXPECT_EQ(messageOf("solid s\nendsolid s\n"), "mantle.stl:1: no facets found");
}

TEST(StlMessages, BinaryFilesNameTheByteAndWhatWasExpected) {
  EXPECT_EQ(messageOf(binary(2, 2)), "accepted");
  EXPECT_EQ(messageOf(std::string(40, 'x')), "mantle.stl:byte 0: binary STL shorter than its 84-byte header");
  EXPECT_EQ(messageOf(binary(3, 2)),
            "mantle.stl:byte 184: binary STL truncated: header says 3 facets (234 bytes), file has 184");
  EXPECT_EQ(messageOf(binary(2, 2, 1, std::numeric_limits<float>::infinity())),
            "mantle.stl:byte 134: facet 1 has a non-finite vertex");
  EXPECT_EQ(messageOf(binary(0, 0)), "mantle.stl:byte 80: no facets");
}

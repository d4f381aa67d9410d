// SPDX-License-Identifier: Apache-2.0
// The project-file fuzzer's corpus (tests/fuzz/corpus/project_file), replayed through the
// ordinary build: every input opens as a project, or is refused as InputError naming the file.
#include <gtest/gtest.h>

#include <QString>
#include <filesystem>
#include <fstream>
#include <string>

#include "gui/app/ProjectFile.h"
#include "libanalysis/common/InputError.h"
#include "tests/fuzz/CorpusReplay.h"
#include "tests/support/TestFolder.h"

TEST(ProjectFuzzCorpus, EveryInputOpensOrIsRefusedAsInputError) {
  const auto o = powdertwin::testing::replayCorpus<powdertwin::InputError>("project_file", [](const std::filesystem::path& file) {
    (void)powdertwin::gui::loadProject(QString::fromStdString(file.string()));
  });
  EXPECT_GE(o.inputs, 1u);
  EXPECT_GT(o.read, 0u);
}

namespace {

std::string messageOfProject(const std::string& name, const std::string& bytes) {
  const std::filesystem::path file = powdertwin::testing::testFolder() / name;
  std::ofstream(file, std::ios::binary) << bytes;
  try {
    (void)powdertwin::gui::loadProject(QString::fromStdString(file.string()));
  } catch (const powdertwin::InputError& e) {
    return std::string(e.what()).substr(file.parent_path().string().size() + 1);  // from the file's name on
  }
  return "opened";
}

}  // namespace

// Each way a project file can be unusable, with the message checked: the file, the place and
// what was expected.
TEST(ProjectFileMessages, NameTheFileThePlaceAndWhatWasExpected) {
  const std::string format = std::string("\"format\": \"") + powdertwin::gui::kProjectFormat + "\"";
  EXPECT_EQ(messageOfProject("ok.ptproj", "{" + format + ", \"format_version\": 1, \"views\": {}}"), "opened");
  EXPECT_EQ(messageOfProject("empty.ptproj", "  \n"), "empty.ptproj: the project file is empty");
  const std::string cut = messageOfProject("cut.ptproj", "{" + format + ",\n \"views\": {\"shear\": [1, 2");
  EXPECT_EQ(cut.rfind("cut.ptproj:2:", 0), 0u) << cut;
  EXPECT_NE(cut.find("not valid JSON"), std::string::npos) << cut;
  EXPECT_EQ(messageOfProject("array.ptproj", "[1, 2]"), "array.ptproj:1:1: expected a JSON object at the top of a project file");
  EXPECT_EQ(messageOfProject("other.ptproj", "{\"format\": \"something else\", \"views\": {}}"),
            std::string("other.ptproj: not a PowderTwin project (expected \"format\": \"") +
                powdertwin::gui::kProjectFormat + "\")");
  EXPECT_EQ(messageOfProject("newer.ptproj", "{" + format + ", \"format_version\": 99, \"views\": {}}"),
            "newer.ptproj: written by a newer PowderTwin (project format 99); please update");
  EXPECT_EQ(messageOfProject("noviews.ptproj", "{" + format + ", \"format_version\": 1}"),
            "noviews.ptproj: expected an object \"views\"");
}

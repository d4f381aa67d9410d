// The project-file fuzzer's corpus (tests/fuzz/corpus/project_file), replayed through the
// ordinary build: every input opens as a project, or is refused as InputError naming the file.
#include <gtest/gtest.h>

#include <QString>

#include "gui/app/ProjectFile.h"
#include "libanalysis/common/InputError.h"
#include "tests/fuzz/CorpusReplay.h"

TEST(ProjectFuzzCorpus, EveryInputOpensOrIsRefusedAsInputError) {
  const auto o = powdertwin::testing::replayCorpus<powdertwin::InputError>("project_file", [](const std::filesystem::path& file) {
    (void)powdertwin::gui::loadProject(QString::fromStdString(file.string()));
  });
  EXPECT_GE(o.inputs, 1u);
  EXPECT_GT(o.read, 0u);
}

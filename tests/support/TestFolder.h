// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a test may write. Every test program (linked with tests/support's main) makes a folder of
// its own with a unique name in the system's temporary folder and points TMPDIR at it, so that
// whatever the test, the programs it starts and the libraries write "to the temporary folder"
// lands there and two test runs on one machine never meet. Inside it each test has its own
// folder, made when first asked for: removed when the test passes, kept (and its path printed)
// when it fails. The program's folder goes when every test passed.
#include <filesystem>
#include <string>

namespace powdertwin::testing {

// The running test's own folder, <program folder>/<Suite>.<Test> (made on the first call). Outside
// a test (a suite's set-up) the suite's, outside a suite the program's.
std::filesystem::path testFolder();

// An empty folder `name` in the running test's folder (emptied if the test made it before).
std::filesystem::path testFolder(const std::string& name);

// The program's folder (TMPDIR while the tests run), for what tests of one program share.
const std::filesystem::path& programFolder();

// For the test main: makes the program's folder and sets TMPDIR (before any test runs), and
// watches the tests to remove or keep their folders; then, after the run, removes the program's
// folder when every test passed, else says where the files are. `name` names the folder.
void openTestFolders(const std::string& name);
void closeTestFolders(bool passed);

}  // namespace powdertwin::testing

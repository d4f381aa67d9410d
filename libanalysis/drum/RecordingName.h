// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a drum recording's file name says about it: lab videos are named after their drum speed
// ("exp_44rpm.mp4", "lab-c 98 rpm.avi"), which `powdertwin drum compare` and the desktop
// application take as the rpm when none is given.
#include <optional>
#include <string>

namespace powdertwin::drum {

// The number before an "rpm" token in the file name (not the folders), case-insensitive, with
// an optional space, '_' or '-' between; nothing when there is none.
std::optional<double> rpmFromFileName(const std::string& path);

}  // namespace powdertwin::drum

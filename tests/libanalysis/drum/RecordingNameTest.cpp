// SPDX-License-Identifier: Apache-2.0
// The drum speed a recording's file name gives: the number before "rpm" in the name only.
#include <gtest/gtest.h>

#include "libanalysis/drum/RecordingName.h"

using powdertwin::drum::rpmFromFileName;

TEST(RecordingName, TheNumberBeforeRpmInTheFileName) {
  EXPECT_EQ(rpmFromFileName("data/drum/exp_44rpm.mp4"), 44.0);
  EXPECT_EQ(rpmFromFileName("lab-c_132RPM.avi"), 132.0);
  EXPECT_EQ(rpmFromFileName("run 98.5 rpm.mkv"), 98.5);
  EXPECT_EQ(rpmFromFileName("twin_12-rpm_seed3.mp4"), 12.0);
}

TEST(RecordingName, NoSpeedWhenTheNameHasNone) {
  EXPECT_FALSE(rpmFromFileName("exp.mp4").has_value());
  EXPECT_FALSE(rpmFromFileName("/videos/44rpm/exp.mp4").has_value()) << "a folder's name is not the file's";
  EXPECT_FALSE(rpmFromFileName("rpm.mp4").has_value());
}

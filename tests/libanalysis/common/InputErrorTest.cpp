// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "libanalysis/common/InputError.h"

TEST(InputError, NamesFileLineAndColumn) {
  const powdertwin::InputError e("run1.txt", 12, 3, "expected a number, got 'abc'");
  EXPECT_STREQ(e.what(), "run1.txt:12:3: expected a number, got 'abc'");
  EXPECT_EQ(e.line(), 12u);
  EXPECT_EQ(e.column(), 3u);
  EXPECT_EQ(e.problem(), "expected a number, got 'abc'");
}

TEST(InputError, WithoutLocationNamesOnlyTheFile) {
  const powdertwin::InputError e("empty.txt", "the file is empty");
  EXPECT_STREQ(e.what(), "empty.txt: the file is empty");
}

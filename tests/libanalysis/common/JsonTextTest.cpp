// SPDX-License-Identifier: Apache-2.0
// JSON text as every reader of our JSON files takes it: broken text and numbers no double can hold
// are InputErrors naming the file, line and column, never the JSON library's own exceptions.
#include <gtest/gtest.h>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/JsonFields.h"

using powdertwin::InputError;
using powdertwin::parseJsonText;

TEST(JsonText, BrokenTextNamesLineAndColumn) {
  try {
    parseJsonText("{\n  \"a\": 1,\n  \"b\": ]\n}", "set.json");
    FAIL() << "broken JSON was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u) << e.what();
    EXPECT_NE(e.problem().find("not valid JSON"), std::string::npos) << e.what();
  }
}

TEST(JsonText, ANumberBeyondADoubleIsAnInputErrorWhereItStands) {
  // Found by the calibration-config fuzzer: the JSON library throws out_of_range for it, which
  // no reader expected, and the program died.
  try {
    parseJsonText("{\n  \"budget\": 33E3332\n}", "config.json");
    FAIL() << "an overflowing number was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2u) << e.what();
    EXPECT_EQ(e.column(), 13u) << e.what();
    EXPECT_NE(e.problem().find("33E3332 is out of the range of a double"), std::string::npos) << e.what();
  }
}

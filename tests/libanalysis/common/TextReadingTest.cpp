// SPDX-License-Identifier: Apache-2.0
// Shared text reading: encodings, line endings, delimiters, numbers.
#include <gtest/gtest.h>

#include "libanalysis/common/DelimitedFields.h"
#include "libanalysis/common/InputError.h"
#include "libanalysis/common/NumberParsing.h"
#include "libanalysis/common/TextDecoding.h"
#include "libanalysis/common/TextLines.h"

using namespace powdertwin;
using namespace powdertwin::text;

TEST(TextDecoding, RecognisesUtf8BomAndLatin1) {
  const DecodedText plain = decodeText("Höhe [mm]\n", "a.txt");
  EXPECT_EQ(plain.encoding, TextEncoding::Utf8);
  EXPECT_EQ(plain.utf8, "Höhe [mm]\n");

  const DecodedText bom = decodeText("\xEF\xBB\xBFZeit\n", "b.txt");
  EXPECT_EQ(bom.encoding, TextEncoding::Utf8WithBom);
  EXPECT_EQ(bom.utf8, "Zeit\n");

  const DecodedText latin = decodeText("H\xF6he [mm]\r\nSch\xFC" "ttdichte\r\n", "c.txt");
  EXPECT_EQ(latin.encoding, TextEncoding::Latin1);
  EXPECT_EQ(latin.utf8, "Höhe [mm]\r\nSchüttdichte\r\n");
  EXPECT_EQ(utf8ToLatin1(latin.utf8), "H\xF6he [mm]\r\nSch\xFCttdichte\r\n");
}

TEST(TextDecoding, RejectsBinaryWithItsPosition) {
  try {
    decodeText(std::string("Zeit;Tau\n1;2\n3;\0\x01", 18), "bin.dat");
    FAIL() << "binary data accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.column(), 3u);
    EXPECT_NE(e.problem().find("binary"), std::string::npos) << e.what();
  }
  EXPECT_THROW(decodeText("\xFF\xFEZ\0e\0", "utf16.txt"), InputError);
  EXPECT_THROW(decodeText("", "empty.txt"), InputError);
  EXPECT_THROW(decodeText(" \r\n\t\n", "blank.txt"), InputError);
}

TEST(TextDecoding, NoBreakSpacesAloneAreABlankFile) {
  // trim() strips U+00A0, so the decoder must call such a file blank too (it once passed the
  // decoder and left the reader without a single line).
  for (const std::string& bytes : {std::string("\xC2\xA0"), std::string("\xC2\xA0\xC2\xA0\r\n\xC2\xA0\n"),
                                  std::string("\xA0"), std::string("\xA0 \xA0\r\n\t\xA0")}) {
    try {
      decodeText(bytes, "nbsp.txt");
      FAIL() << "blank file accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "nbsp.txt");
      EXPECT_NE(e.problem().find("white space"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(isBlank("\xC2\xA0 \t\r\n\f"));
  EXPECT_FALSE(isBlank("\xC2\xA0x"));
  EXPECT_FALSE(isBlank("\n\n\xC2"));  // a lone lead byte is not blank
  EXPECT_NO_THROW(decodeText("\xC2\xA0;\n", "one.txt"));
}

TEST(TextDecoding, TruncatedUtf8SequenceIsNotUtf8) {
  EXPECT_TRUE(isValidUtf8("σ τ"));
  EXPECT_FALSE(isValidUtf8("\xCF"));          // cut off
  EXPECT_FALSE(isValidUtf8("\xC0\x80"));      // overlong
  EXPECT_FALSE(isValidUtf8("\xED\xA0\x80"));  // surrogate
}

TEST(TextLines, SplitsEveryLineEnding) {
  const auto lines = splitLines("a\r\nb\nc\rd");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].text, "a");
  EXPECT_EQ(lines[3].text, "d");
  EXPECT_EQ(lines[3].number, 4u);
  EXPECT_STREQ(dominantLineEnding("a\r\nb\r\nc\n"), "CRLF");
  EXPECT_STREQ(dominantLineEnding("a\nb\n"), "LF");
  EXPECT_EQ(characterColumn("σ;τ;x", 5), 4u);  // σ and τ are two bytes each
}

TEST(DelimitedFields, SplitsWithColumnsAndQuotes) {
  const auto f = splitFields(" 1,5 ;\"a;b\" ; x", ';');
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].text, "1,5");
  EXPECT_EQ(f[0].column, 2u);
  EXPECT_EQ(f[1].text, "a;b");
  EXPECT_EQ(f[2].text, "x");
  EXPECT_EQ(f[2].column, 15u);
}

TEST(DelimitedFields, DetectsTheDelimiterFromTheTable) {
  auto lines = [](const char* t) { return splitLines(t); };
  EXPECT_EQ(detectDelimiter(lines("Probe;NMC\nZeit;Sigma;Tau\n0,0;1,5;2,5\n1,0;1,5;2,6\n")), ';');
  EXPECT_EQ(detectDelimiter(lines("time\tsigma\ttau\n0.0\t1.5\t2.5\n")), '\t');
  EXPECT_EQ(detectDelimiter(lines("time,sigma,tau\n0.0,1.5,2.5\n1,2,3\n")), ',');
  EXPECT_EQ(detectDelimiter(lines("just words\nmore words\n")), '\0');
}

TEST(NumberParsing, AcceptsBothNotationsStrictly) {
  EXPECT_DOUBLE_EQ(*parseNumber("1.5e3", '.'), 1500.0);
  EXPECT_DOUBLE_EQ(*parseNumber("-0,25", ','), -0.25);
  EXPECT_DOUBLE_EQ(*parseNumber("+7", '.'), 7.0);
  EXPECT_FALSE(parseNumber("1,5", '.'));
  EXPECT_FALSE(parseNumber("1.234,5", ','));
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "", "1.5 kPa", "abc", "1..2", "--1", "e5"})
    EXPECT_FALSE(parseNumber(bad, '.')) << bad;
}

TEST(NumberParsing, FieldErrorNamesLineColumnAndHint) {
  const Field f{"1,25", 9};
  try {
    parseNumberField(f, '.', "x.csv", 12, "shear stress [kPa]");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "x.csv");
    EXPECT_EQ(e.line(), 12u);
    EXPECT_EQ(e.column(), 9u);
    EXPECT_NE(e.problem().find("shear stress"), std::string::npos);
    EXPECT_NE(e.problem().find("decimal"), std::string::npos) << e.what();
  }
  std::vector<std::vector<Field>> rows{{{"0,5", 1}, {"12", 5}}};
  EXPECT_EQ(detectDecimalSeparator(rows, ';'), ',');
  EXPECT_EQ(detectDecimalSeparator(rows, ','), '.');
}

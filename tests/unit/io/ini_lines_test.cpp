// The strict ini line grammar: every line is a blank, a comment, a section, key = value or an
// @define, and every other line is an error naming the file and the line.
#include "io/ini_lines.hpp"

#include <gtest/gtest.h>

#include <string>

#include "agtrack/io/config.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace {

IniText parse(const std::string& text) { return parseIniLines(text, "t.ini"); }

void expectLineError(const std::string& text, std::initializer_list<const char*> fragments) {
  test::expectThrowWith<ConfigError>([&] { parse(text); }, fragments);
}

TEST(IniLines, ReadsSectionsKeysCommentsAndDefinesWithTheirLines) {
  const IniText ini = parse(
      "\xEF\xBB\xBF// header\n# hash\n; semicolon\n\n@define V 0.3  // why\n[Robot]  // c\n"
      "v_max = ${V}  // note\nx0=1\r\n[reference]\n");
  ASSERT_EQ(ini.entries.size(), 2u);
  EXPECT_EQ(ini.entries[0].section, "Robot");
  EXPECT_EQ(ini.entries[0].key, "v_max");
  EXPECT_EQ(ini.entries[0].value, "0.3");
  EXPECT_EQ(ini.entries[0].line, 7);
  EXPECT_EQ(ini.entries[1].value, "1");
  ASSERT_EQ(ini.sections.size(), 2u);
  EXPECT_EQ(ini.sections[1].section, "reference");
  EXPECT_EQ(ini.sections[1].line, 9);
}

TEST(IniLines, DefinesExpandInLaterDefinesAndAnywhereInAValue) {
  const IniText ini = parse("@define A 1\n@define B ${A} 2\n[mpc]\nv = [${B}; 3 ${A}]\n");
  EXPECT_EQ(ini.entries[0].value, "[1 2; 3 1]");
}

TEST(IniLines, LinesThatAreNoIniLineAreErrorsNamingFileAndLine) {
  expectLineError("[simulation]\nseed 5\n", {"t.ini:2:", "'seed 5'", "not a section"});
  expectLineError("[simulation]\n = 5\n", {"t.ini:2:", "no key"});
  expectLineError("[simulation]\nse ed = 5\n", {"t.ini:2:", "'se ed' is not a key"});
  expectLineError("[simulation\n", {"t.ini:1:", "malformed section header"});
  expectLineError("[]\n", {"t.ini:1:", "malformed section header"});
  expectLineError("[a] b = 1\n", {"t.ini:1:", "malformed section header"});
  expectLineError("seed = 1\n[simulation]\n", {"t.ini:1:", "before any [section]"});
  expectLineError("[s]\nx = 1 \\\n2\n", {"t.ini:2:", "continuation"});
}

TEST(IniLines, DirectivesOtherThanDefineAreRejected) {
  expectLineError("@include other.ini\n[s]\n", {"t.ini:1:", "'@include'", "copy the included"});
  expectLineError("[s]\n@foo\n", {"t.ini:2:", "'@foo'"});
  expectLineError("@define\n[s]\n", {"t.ini:1:", "@define needs a NAME"});
  expectLineError("@define 5x 1\n[s]\n", {"t.ini:1:", "@define needs a NAME"});
  expectLineError("@defineX 1\n[s]\n", {"t.ini:1:", "'@defineX'"});
  expectLineError("@define A 1\n@define A 2\n[s]\n", {"t.ini:2:", "already defined on line 1"});
}

TEST(IniLines, ExpansionErrorsNameTheLine) {
  expectLineError("[s]\nk = ${NOPE}\n", {"t.ini:2:", "unknown variable ${NOPE}"});
  expectLineError("[s]\nk = ${NOPE\n", {"t.ini:2:", "without a closing"});
  expectLineError("[s]\nk = $eval{(((}\n", {"t.ini:2:", "$eval{...} is not supported"});
  expectLineError("[s]\nk = $env{HOME}\n", {"t.ini:2:", "$env{...} is not supported"});
}

TEST(IniLines, DefinesThatDoubleEachLineHitTheValueCap) {
  std::string text = "@define A " + std::string(64, 'x') + "\n";
  std::string prev = "A";
  for (int i = 0; i < 12; ++i) {
    const std::string name = "D" + std::to_string(i);
    text += "@define " + name + " ${" + prev + "}${" + prev + "}\n";
    prev = name;
  }
  expectLineError(text + "[s]\n", {"t.ini:", "value too long"});
}

TEST(IniLines, RepeatedKeysAndSectionsAreErrors) {
  expectLineError("[s]\nk = 1\nK = 2\n", {"t.ini:3:", "duplicate key 'K'", "line 2"});
  expectLineError("[s]\nk = 1\n[S]\n", {"t.ini:3:", "section [S] appears again", "line 1"});
}

TEST(IniLines, BinaryBytesAreErrors) {
  expectLineError(std::string("[s]\nk = 1\0\n", 11), {"t.ini:2:", "NUL byte"});
  expectLineError("[s]\nk = 1\x01\n", {"t.ini:2:", "control character 0x01"});
}

TEST(IniLines, TextWithoutAnySectionIsAnError) {
  expectLineError("", {"t.ini", "no [section]"});
  expectLineError("// only a comment\n", {"t.ini", "no [section]"});
}

}  // namespace
}  // namespace agtrack

// The one strict YAML reader: required and optional keys, unknown and duplicate keys, finite
// numbers, integers in decimal and hex, lists, enum tables both ways, and errors that name the
// file, the line and the key path.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "hgv/config/enum_table.h"
#include "hgv/config/yaml_reader.h"

namespace hgv::config {
namespace yaml_reader_test {

enum class Colour { kRed, kGreen };
const EnumTable<Colour> kColours{{Colour::kRed, "red"}, {Colour::kGreen, "green"}};

// The message of the ConfigError `read` throws on the document `text` ("" if none).
template <typename Read>
std::string ErrorOf(const std::string& text, Read read) {
  try {
    YamlReader root = YamlReader::Parse(text, "t.yaml");
    read(root);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, ReadsRequiredAndOptionalValues) {
  YamlReader root = YamlReader::Parse(
      "a: 1.5\nb: {n: 0x7FF, flag: true, name: rudder}\nlist: [1, 2, 3]\ncolour: green\n",
      "t.yaml");
  EXPECT_EQ(root.Number("a"), 1.5);
  EXPECT_EQ(root.Number("missing", 4.25), 4.25);
  YamlReader b = root.Map("b");
  EXPECT_EQ(b.Integer("n"), 2047);
  EXPECT_TRUE(b.Bool("flag"));
  EXPECT_EQ(b.String("name"), "rudder");
  EXPECT_EQ(b.String("other", "x"), "x");
  b.Finish();
  EXPECT_EQ(root.Numbers("list", 3), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(root.Enum("colour", kColours), Colour::kGreen);
  EXPECT_EQ(root.Enum("shade", kColours, Colour::kRed), Colour::kRed);
  root.Finish();
}

TEST(YamlReader, ErrorsNameFileLineAndKeyPath) {
  EXPECT_EQ(ErrorOf("a: 1\nb:\n  c: 2\n  d: 3\n",
                    [](YamlReader& r) {
                      r.Number("a");
                      YamlReader b = r.Map("b");
                      b.Number("c");
                      b.Finish();
                    }),
            "t.yaml:4: b.d: unknown key (expected one of: c)");
  EXPECT_EQ(ErrorOf("a: 1\nb: {}\n", [](YamlReader& r) { r.Map("b").Number("c"); }),
            "t.yaml:2: b.c: missing required key");
  EXPECT_EQ(ErrorOf("a: fast\n", [](YamlReader& r) { r.Number("a"); }),
            "t.yaml:1: a: expected a number, got 'fast'");
  EXPECT_EQ(ErrorOf("a: [1, x]\n", [](YamlReader& r) { r.Numbers("a", 2); }),
            "t.yaml:1: a[1]: expected a number, got 'x'");
  EXPECT_EQ(ErrorOf("a: [1]\n", [](YamlReader& r) { r.Numbers("a", 2); }),
            "t.yaml:1: a: expected a list of 2 elements, got 1");
  EXPECT_EQ(ErrorOf("a: [unclosed\n", [](YamlReader&) {}).rfind("t.yaml:", 0), 0u);
}

TEST(YamlReader, RejectsDuplicateKeysAtAnyDepth) {
  // yaml-cpp keeps both entries and answers with the first: the bad 7 would hide behind 0.5.
  EXPECT_EQ(ErrorOf("g: {start: 0.5, start: 7}\n", [](YamlReader& r) { r.Map("g"); }),
            "t.yaml:1: g.start: duplicate key (first at line 1; YAML would silently keep only "
            "one)");
  // Both lines are named: the second where the error points, the first in the message.
  EXPECT_EQ(ErrorOf("a: 1\nb: 2\na: 3\n", [](YamlReader&) {}),
            "t.yaml:3: a: duplicate key (first at line 1; YAML would silently keep only one)");
}

TEST(YamlReader, NumbersMustBeFiniteAndIntegersWhole) {
  EXPECT_EQ(ErrorOf("a: .inf\n", [](YamlReader& r) { r.Number("a"); }),
            "t.yaml:1: a: must be finite, got '.inf'");
  EXPECT_EQ(ErrorOf("a: .nan\n", [](YamlReader& r) { r.Number("a", 0.0); }),
            "t.yaml:1: a: must be finite, got '.nan'");
  EXPECT_EQ(ErrorOf("a: 2.5\n", [](YamlReader& r) { r.Integer("a"); }),
            "t.yaml:1: a: expected an integer (decimal or 0x hex), got '2.5'");
  EXPECT_EQ(ErrorOf("a: 300\n", [](YamlReader& r) { r.IntegerIn("a", 0, 0, 232); }),
            "t.yaml:1: a: must be an integer in 0..232, got 300");
  EXPECT_EQ(ErrorOf("a: -1\n", [](YamlReader& r) { r.Unsigned("a"); }),
            "t.yaml:1: a: expected a non-negative integer, got '-1'");
  EXPECT_EQ(ErrorOf("a: 0\n", [](YamlReader& r) { r.PositiveNumber("a"); }),
            "t.yaml:1: a: must be > 0, got 0");
}

TEST(EnumTable, ParsesAndNamesBothWaysAndListsTheChoices) {
  EXPECT_EQ(kColours.Find("red"), Colour::kRed);
  EXPECT_FALSE(kColours.Find("blue").has_value());
  EXPECT_STREQ(kColours.Name(Colour::kGreen), "green");
  EXPECT_STREQ(kColours.Name(static_cast<Colour>(7)), "?");
  EXPECT_EQ(ErrorOf("c: blue\n", [](YamlReader& r) { r.Enum("c", kColours); }),
            "t.yaml:1: c: must be one of: red, green (got 'blue')");
}

// RFC 3629: multi-byte characters are text; a lone continuation byte, an overlong form (C0 80 for
// NUL) and an encoded surrogate (ED A0 80 = U+D800) are not. The position is line:column in bytes.
TEST(YamlReader, DocumentsMustBeUtf8AndTheBadByteIsNamed) {
  const auto name_of = [](const std::string& text) {
    return ErrorOf(text, [](YamlReader& r) { (void)r.String("name"); });
  };
  EXPECT_EQ(name_of("name: \"\xCE\x94 \xE2\x82\xAC \xF0\x9F\x9A\x80\"\n"), "");
  EXPECT_EQ(name_of("a: 1\nname: x\xFFy\n"),
            "t.yaml:2:8: byte 0xFF is not valid UTF-8 (a config is UTF-8 text)");
  EXPECT_EQ(name_of("name: \x80\n"),
            "t.yaml:1:7: byte 0x80 is not valid UTF-8 (a config is UTF-8 text)");
  EXPECT_EQ(name_of("name: a\xC0\x80\n"),
            "t.yaml:1:8: byte 0xC0 is not valid UTF-8 (a config is UTF-8 text)");
  EXPECT_EQ(name_of("name: \xED\xA0\x80\n"),
            "t.yaml:1:7: byte 0xED is not valid UTF-8 (a config is UTF-8 text)");
  EXPECT_EQ(name_of("name: \xE2\x82\n"),  // cut short by the newline
            "t.yaml:1:7: byte 0xE2 is not valid UTF-8 (a config is UTF-8 text)");
}

// The size is checked before the file is read: a file over 1 MiB never reaches the parser; one
// just under it (comments) loads.
TEST(YamlReader, FilesOverOneMebibyteAreRefusedBeforeParsing) {
  const std::string dir = ::testing::TempDir();
  const std::string big = dir + "/hgv_big_config.yaml";
  const std::string line(63, '#');
  {
    std::ofstream f(big, std::ios::binary);
    f << "name: big\n";
    for (int i = 0; i < (1 << 20) / 64; ++i) f << line << "\n";
  }
  std::string error;
  try {
    YamlReader::LoadFile(big);
  } catch (const ConfigError& e) {
    error = e.what();
  }
  EXPECT_EQ(error, big + ": " + std::to_string(10 + (1 << 20)) +
                       " bytes, more than the 1048576 a config document may have");
  const std::string fits = dir + "/hgv_fits_config.yaml";
  {
    std::ofstream f(fits, std::ios::binary);
    f << "name: fits\n";
    for (int i = 0; i < (1 << 20) / 64 - 1; ++i) f << line << "\n";
  }
  YamlReader reader = YamlReader::LoadFile(fits);
  EXPECT_EQ(reader.String("name"), "fits");
  std::remove(big.c_str());
  std::remove(fits.c_str());
}

}  // namespace yaml_reader_test
}  // namespace hgv::config

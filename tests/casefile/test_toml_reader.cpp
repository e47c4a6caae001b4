// Strict TOML reading: types, ranges, unknown keys, and that errors carry file, key and line.
#include <gtest/gtest.h>

#include <vca/common/error.hpp>
#include "toml_reader.hpp"

using vca::common::InputError;
using vca::casefile::TomlReader;

namespace {
toml::table parse(std::string_view s) { return toml::parse(s); }
}  // namespace

TEST(TomlReader, ReadsScalarsAndAcceptsIntegersAsDoubles) {
  const auto t = parse("a = 3\nb = 2.5\nname = \"x\"\nflag = true\n");
  TomlReader r("case.toml", t);
  EXPECT_DOUBLE_EQ(r.get_double("a"), 3.0);
  EXPECT_DOUBLE_EQ(r.get_double("b"), 2.5);
  EXPECT_EQ(r.get_string("name"), "x");
  EXPECT_TRUE(r.get_bool("flag", false));
  EXPECT_DOUBLE_EQ(r.get_double("missing", 7.0), 7.0);
  EXPECT_NO_THROW(r.finish());
}

TEST(TomlReader, UnknownKeyNamesFileKeyAndLine) {
  const auto t = parse("[cvca]\nr_mm = 15\nrr_mm = 3\n");
  TomlReader top("case.toml", t);
  auto c = top.sub("cvca");
  c.get_double("r_mm");
  try {
    c.finish();
    FAIL() << "expected InputError";
  } catch (const vca::common::InputError& e) {
    EXPECT_EQ(e.file(), "case.toml");
    EXPECT_EQ(e.key(), "cvca.rr_mm");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
  }
}

TEST(TomlReader, WrongTypeAndNegativeAreReported) {
  const auto t = parse("g_mm = \"five\"\nr_mm = -2\n");
  TomlReader r("c.toml", t);
  try {
    r.get_double("g_mm");
    FAIL();
  } catch (const vca::common::InputError& e) {
    EXPECT_EQ(e.key(), "g_mm");
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.reason().find("expected a number"), std::string::npos);
  }
  try {
    r.get_positive("r_mm");
    FAIL();
  } catch (const vca::common::InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.reason().find("positive"), std::string::npos);
  }
}

TEST(TomlReader, MissingKeyIsReported) {
  const auto t = parse("[mesh]\nsize_mm = 1\n");
  TomlReader top("c.toml", t);
  auto m = top.sub("mesh");
  try {
    m.get_double("order");
    FAIL();
  } catch (const vca::common::InputError& e) {
    EXPECT_EQ(e.key(), "mesh.order");
    EXPECT_NE(e.reason().find("missing"), std::string::npos);
  }
}

TEST(TomlReader, ChoiceAndArrays) {
  const auto t = parse("type = \"open\"\nxs = [1, 2.5]\nm = [[0, 0], [1, 2]]\nbad = [1, \"a\"]\n");
  TomlReader r("c.toml", t);
  EXPECT_EQ(r.get_choice("type", {"dirichlet", "open"}, "dirichlet"), "open");
  EXPECT_EQ(r.get_double_array("xs"), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(r.get_double_matrix("m")[1][1], 2.0);
  EXPECT_THROW(r.get_double_array("bad"), vca::common::InputError);
  EXPECT_THROW(r.get_choice("type", {"a", "b"}, "a"), vca::common::InputError);
}

TEST(TomlReader, SyntaxErrorCarriesLine) {
  const std::string path = ::testing::TempDir() + "/bad_syntax.toml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("a = 1\nb = = 2\n", f);
    std::fclose(f);
  }
  try {
    TomlReader::parse_file(path);
    FAIL();
  } catch (const vca::common::InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.file(), path);
  }
}

// Every kind of config error, with its exact message (file, line, key path).
#include "phri/core/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {
using phri::config::Error;
using phri::config::Issues;
using phri::config::Reader;

struct LoopSection {
  double rate_hz = 100;
  int history = 1;
  bool enabled = true;
  void read(Reader& r) {
    r.required("rate_hz", rate_hz);
    r.optional("history", history);
    r.optional("enabled", enabled);
  }
  Issues validate() const {
    Issues is;
    phri::config::requireThat(is, rate_hz > 0 && rate_hz <= 2000, "rate_hz",
                              "expected a value in (0, 2000], got " + phri::config::formatNumber(rate_hz));
    return is;
  }
};

struct Root {
  std::string name;
  LoopSection loop;
  std::array<double, 3> offset_mm{};
  std::vector<LoopSection> extra;
  void read(Reader& r) {
    r.required("name", name);
    r.required("loop", loop);
    r.optional("offset_mm", offset_mm);
    r.optional("extra", extra);
  }
};

std::string errorOf(const std::string& yaml) {
  try {
    phri::config::loadString<Root>(yaml, "test.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Config, LoadsValidDocumentWithDefaults) {
  const Root r = phri::config::loadString<Root>("name: arm\nloop:\n  rate_hz: 500\n", "test.yaml");
  EXPECT_EQ(r.name, "arm");
  EXPECT_DOUBLE_EQ(r.loop.rate_hz, 500);
  EXPECT_EQ(r.loop.history, 1);
  EXPECT_TRUE(r.loop.enabled);
}

TEST(Config, UnknownKey) {
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: 500\n  rate_hzz: 3\n"),
            "test.yaml:4: loop.rate_hzz: unknown key (expected one of: enabled, history, rate_hz)");
}

TEST(Config, UnknownTopLevelKey) {
  EXPECT_EQ(errorOf("name: arm\nloop: {rate_hz: 5}\nspeed: 3\n"),
            "test.yaml:3: speed: unknown key (expected one of: extra, loop, name, offset_mm)");
}

TEST(Config, MissingRequiredKey) {
  EXPECT_EQ(errorOf("name: arm\nloop:\n  history: 2\n"), "test.yaml:3: loop.rate_hz: missing required key");
}

TEST(Config, MissingRequiredSection) {
  EXPECT_EQ(errorOf("name: arm\n"), "test.yaml:1: loop: missing required key");
}

TEST(Config, WrongTypeNumber) {
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: fast\n"), "test.yaml:3: loop.rate_hz: expected a number, got 'fast'");
}

TEST(Config, WrongTypeInteger) {
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: 5\n  history: 1.5\n"),
            "test.yaml:4: loop.history: expected an integer, got '1.5'");
}

TEST(Config, WrongTypeBool) {
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: 5\n  enabled: yes\n"),
            "test.yaml:4: loop.enabled: expected true or false, got 'yes'");
}

TEST(Config, WrongTypeMappingExpected) {
  EXPECT_EQ(errorOf("name: arm\nloop: 5\n"), "test.yaml:2: loop: expected a mapping, got '5'");
}

TEST(Config, WrongTypeScalarExpected) {
  EXPECT_EQ(errorOf("name: [a, b]\nloop: {rate_hz: 5}\n"), "test.yaml:1: name: expected a string, got a list");
}

TEST(Config, NonFiniteNumber) {
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: nan\n"), "test.yaml:3: loop.rate_hz: expected a finite number, got nan");
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: .inf\n"), "test.yaml:3: loop.rate_hz: expected a number, got '.inf'");
}

TEST(Config, OutOfRangeFromValidate) {
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: 5000\n"),
            "test.yaml:3: loop.rate_hz: expected a value in (0, 2000], got 5000");
}

TEST(Config, WrongArrayLength) {
  EXPECT_EQ(errorOf("name: arm\nloop: {rate_hz: 5}\noffset_mm: [1, 2]\n"),
            "test.yaml:3: offset_mm: expected 3 values, got 2");
}

TEST(Config, ErrorInsideListNamesIndex) {
  EXPECT_EQ(errorOf("name: arm\nloop: {rate_hz: 5}\nextra:\n  - rate_hz: 10\n  - rate_hz: -1\n"),
            "test.yaml:5: extra[1].rate_hz: expected a value in (0, 2000], got -1");
}

TEST(Config, SyntaxError) {
  EXPECT_EQ(errorOf("name: arm\nloop: {rate_hz: 5\n"), "test.yaml:3: YAML syntax error: end of map flow not found");
}

TEST(Config, TopLevelMustBeMapping) {
  EXPECT_EQ(errorOf("- 1\n- 2\n"), "test.yaml:1: expected a mapping at the top level, got a list");
}

TEST(Config, MissingFile) {
  try {
    phri::config::loadFile<Root>("/nonexistent/phri.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/phri.yaml: cannot open file");
  }
}

TEST(Config, FileNameInMessages) {
  const std::string path = testing::TempDir() + "phri_config_test.yaml";
  std::ofstream(path) << "name: arm\nloop:\n  rate_hz: x\n";
  try {
    phri::config::loadFile<Root>(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: loop.rate_hz: expected a number, got 'x'");
  }
}
// Issue 14: what the docs call invalid is refused, with file, line and key.
TEST(Config, DuplicateKey) {
  EXPECT_EQ(errorOf("name: arm\nloop: {rate_hz: 5}\nname: other\n"), "test.yaml:3: name: duplicate key (first at line 1)");
}

TEST(Config, IntegerNeverWraps) {
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: 5\n  history: 4294967297\n"),
            "test.yaml:4: loop.history: expected an integer in [-2147483648, 2147483647], got 4294967297");
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: 5\n  history: 99999999999999999999\n"),
            "test.yaml:4: loop.history: expected an integer, got '99999999999999999999'");
}

TEST(Config, DecimalOnly) {
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: 0x1F\n"), "test.yaml:3: loop.rate_hz: expected a decimal number, got '0x1F'");
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: 5\n  history: 0x1F\n"),
            "test.yaml:4: loop.history: expected an integer, got '0x1F'");
  EXPECT_EQ(errorOf("name: arm\nloop:\n  rate_hz: 1e3\n"), "no error");  // exponents are decimal
}

TEST(Config, EmptyDocumentIsLineOne) {
  EXPECT_EQ(errorOf(""), "test.yaml:1: expected a mapping at the top level, got nothing (an empty document)");
}

TEST(Config, DirectoryAndOversizedFileRefusedBeforeParsing) {
  const std::string dir = testing::TempDir() + "phri_config_dir";
  std::filesystem::create_directories(dir);
  try {
    phri::config::loadFile<Root>(dir);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, expected a YAML file");
  }
  const std::string big = testing::TempDir() + "phri_config_big.yaml";
  {
    std::ofstream f(big);
    f << "name: arm\nloop: {rate_hz: 5}\njunk:\n";
    for (int i = 0; i < 200000; ++i) f << "  - 123456\n";
  }
  const auto size = std::filesystem::file_size(big);
  try {
    phri::config::loadFile<Root>(big);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), big + ": expected at most 1048576 bytes, got " + std::to_string(size));
  }
}
// A string reaches metrics.json, plots and logs: a non-UTF-8 scenario name left metrics.json empty.
TEST(Config, StringsAreUtf8) {
  EXPECT_EQ(errorOf("name: \"arm\\xFF\"\nloop: {rate_hz: 5}\n"), "no error");  // YAML's escape writes U+00FF as UTF-8
  EXPECT_EQ(errorOf("name: arm\xFF\nloop: {rate_hz: 5}\n"), "test.yaml:1: name: expected UTF-8 text, got byte 0xFF at offset 3");
  EXPECT_EQ(errorOf("name: \xC0\xAF\nloop: {rate_hz: 5}\n"), "test.yaml:1: name: expected UTF-8 text, got byte 0xC0 at offset 0");  // overlong
  EXPECT_EQ(errorOf("name: \xED\xA0\x80\nloop: {rate_hz: 5}\n"), "test.yaml:1: name: expected UTF-8 text, got byte 0xED at offset 0");  // surrogate
  EXPECT_EQ(errorOf("name: caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\xA4\x96\nloop: {rate_hz: 5}\n"), "no error");
  EXPECT_EQ(errorOf("name: ab\xE2\x82\nloop: {rate_hz: 5}\n"), "test.yaml:1: name: expected UTF-8 text, got byte 0xE2 at offset 2");  // truncated
}
}  // namespace

#include "phri/core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace {
namespace fs = std::filesystem;

std::string slurp(const std::string& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(AtomicOfstream, CommittedIsInPlaceUncommittedLeavesThePreviousFile) {
  const std::string file = testing::TempDir() + "phri_atomic_trace.csv";
  fs::remove(file);
  {
    phri::AtomicOfstream f(file);
    f << "t_s\n0.1\n";
    EXPECT_FALSE(fs::exists(file));  // nothing in place while it is written
    f.commit();
  }
  EXPECT_EQ(slurp(file), "t_s\n0.1\n");
  try {
    phri::AtomicOfstream f(file);
    f << "half a tr";
    throw std::runtime_error("the run failed");  // unwinds past it uncommitted
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(file), "t_s\n0.1\n");
  EXPECT_FALSE(fs::exists(file + ".tmp"));
}

TEST(AtomicOfstream, AnUnwritableFileIsAnError) {
  try {
    phri::AtomicOfstream f(testing::TempDir() + "no_such_dir/x.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), testing::TempDir() + "no_such_dir/x.csv.tmp: cannot write");
  }
}
}  // namespace

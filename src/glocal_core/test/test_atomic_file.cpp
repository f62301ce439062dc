// writeFileAtomically / unwritableReason: whole files or none, errors that name the path.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "glocal_core/atomic_file.h"

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(AtomicFile, WritesTheWholeTextAndLeavesNoTemporaryFile) {
  const fs::path dir = fs::temp_directory_path() / ("glocal_atomic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "result.yaml";
  glocal::writeFileAtomically(file.string(), "first\n");
  glocal::writeFileAtomically(file.string(), "second\n");
  EXPECT_EQ(slurp(file), "second\n");
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  EXPECT_EQ(glocal::unwritableReason(file.string()), "");
  fs::remove_all(dir);
}

TEST(AtomicFile, AnUnwritablePathIsAnErrorNamingItAndTouchesNothing) {
  const std::string path = "/nonexistent_glocal_folder/result.yaml";
  try {
    glocal::writeFileAtomically(path, "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_NE(glocal::unwritableReason(path), "");
  EXPECT_FALSE(fs::exists(path));
}

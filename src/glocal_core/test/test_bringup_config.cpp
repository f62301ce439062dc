// bringupConfigDir: the share directory of the binary's own workspace first, then
// CMAKE_PREFIX_PATH; a clear error naming every place when none holds planner.yaml.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "glocal_core/bringup_config.h"

namespace glocal {
namespace {

namespace fs = std::filesystem;

class BringupConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("glocal_bringup_config_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  // A workspace prefix with share/glocal_bringup/config/planner.yaml.
  std::string workspace(const std::string& name) {
    const fs::path config = root_ / name / "share/glocal_bringup/config";
    fs::create_directories(config);
    std::ofstream(config / "planner.yaml") << "population: 10\n";
    return (root_ / name).string();
  }
  fs::path root_;
};

TEST_F(BringupConfig, TheBinarysOwnWorkspaceComesFirst) {
  const std::string install = workspace("install"), devel = workspace("devel");
  EXPECT_EQ(bringupConfigDir(install + "/lib/glocal_sim/glocal_sim", devel),
            install + "/share/glocal_bringup/config");
}

TEST_F(BringupConfig, ACommandInTheWorkspacesBinFindsItToo) {
  const std::string install = workspace("install"), devel = workspace("devel");
  EXPECT_EQ(bringupConfigDir(install + "/bin/glocal_sim", devel), install + "/share/glocal_bringup/config");
}

TEST_F(BringupConfig, ElseTheFirstWorkspaceOnThePrefixPathThatHasOne) {
  const std::string a = workspace("a"), b = workspace("b");
  const std::string empty = (root_ / "empty").string();
  EXPECT_EQ(bringupConfigDir("/nowhere/lib/glocal_planner/glocal_plan", empty + "::" + b + ":" + a),
            b + "/share/glocal_bringup/config");
}

TEST_F(BringupConfig, AFolderWithoutPlannerYamlDoesNotCount) {
  fs::create_directories(root_ / "bare/share/glocal_bringup/config");
  const std::string good = workspace("good");
  EXPECT_EQ(bringupConfigDir((root_ / "bare/lib/glocal_sim/glocal_sim").string(), good),
            good + "/share/glocal_bringup/config");
}

TEST_F(BringupConfig, NoneFoundNamesEveryPlaceLookedAt) {
  try {
    bringupConfigDir("/x/lib/glocal_sim/glocal_sim", "/y:/z");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/x/share/glocal_bringup/config"), std::string::npos) << what;
    EXPECT_NE(what.find("/y/share/glocal_bringup/config"), std::string::npos) << what;
    EXPECT_NE(what.find("/z/share/glocal_bringup/config"), std::string::npos) << what;
    EXPECT_NE(what.find("--config-dir"), std::string::npos) << what;
  }
}

// The build's own devel space: this test binary is <devel>/lib/glocal_core/glocal_core_test.
TEST(BringupConfigOfThisBuild, TheDevelSpaceServesTheCommittedConfig) {
  const fs::path found = bringupConfigDir();
  EXPECT_TRUE(fs::equivalent(found / "planner.yaml", fs::path(GLOCAL_MISSIONS_DIR) / ".." / "planner.yaml")) << found;
}

}  // namespace
}  // namespace glocal

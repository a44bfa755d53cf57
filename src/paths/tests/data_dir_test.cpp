#include "paths/data_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

// Restores PENSCRIPT_DATA as the test found it, so no other test sees this one's setting.
class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* env = std::getenv("PENSCRIPT_DATA")) saved_ = env, had_ = true;
  }
  void TearDown() override {
    if (had_) {
      setenv("PENSCRIPT_DATA", saved_.c_str(), 1);
    } else {
      unsetenv("PENSCRIPT_DATA");
    }
  }
  std::string saved_;
  bool had_ = false;
};

TEST_F(DataDirTest, EnvironmentNamesTheFolder) {
  setenv("PENSCRIPT_DATA", "/opt/penscript-data", 1);
  EXPECT_EQ(paths::data_dir(), "/opt/penscript-data");
}

TEST_F(DataDirTest, WithoutEnvironmentTheSourceTreeHoldsTheShippedData) {
  unsetenv("PENSCRIPT_DATA");
  EXPECT_TRUE(std::filesystem::exists(paths::data_dir() + "/profiles/default.json"));
}

TEST_F(DataDirTest, AnEmptyEnvironmentCountsAsUnset) {
  setenv("PENSCRIPT_DATA", "", 1);
  EXPECT_TRUE(std::filesystem::exists(paths::data_dir() + "/profiles/default.json"));
}

}  // namespace

#include "paths/user_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace {

// Restores an environment variable when the test ends.
struct SavedEnv {
  explicit SavedEnv(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) value_ = v;
  }
  ~SavedEnv() {
    if (value_) {
      ::setenv(name_, value_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  const char* name_;
  std::optional<std::string> value_;
};

TEST(UserDataDir, XdgDataHomeFirstThenHomeThenNothing) {
  SavedEnv xdg("XDG_DATA_HOME"), home("HOME");
  ::setenv("XDG_DATA_HOME", "/x/data", 1);
  ::setenv("HOME", "/home/ada", 1);
  EXPECT_EQ(paths::user_data_dir(), "/x/data/penscript");
  ::setenv("XDG_DATA_HOME", "", 1);
  EXPECT_EQ(paths::user_data_dir(), "/home/ada/.local/share/penscript");
  ::unsetenv("HOME");
  EXPECT_FALSE(paths::user_data_dir());
}

}  // namespace

#include "data_dir.h"

#include <cstdlib>

namespace paths {

std::string data_dir() {
  if (const char* env = std::getenv("PENSCRIPT_DATA"); env && *env) return env;
  return PENSCRIPT_SOURCE_DIR;
}

}  // namespace paths

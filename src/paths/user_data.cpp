#include "paths/user_data.h"

#include <cstdlib>

namespace paths {

std::optional<std::string> user_data_dir() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) {
    return std::string(xdg) + "/penscript";
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return std::string(home) + "/.local/share/penscript";
  }
  return std::nullopt;
}

}  // namespace paths

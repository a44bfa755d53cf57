// Where penscript keeps what it writes for the user (the job journal, the fleet queue's default
// file): the XDG data folder, $XDG_DATA_HOME/penscript, else ~/.local/share/penscript.
#pragma once
#include <optional>
#include <string>

namespace paths {

// Empty when neither XDG_DATA_HOME nor HOME is set.
std::optional<std::string> user_data_dir();

}  // namespace paths

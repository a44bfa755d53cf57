// Where penscript's shipped data lives, for every stage that reads it: the machine profiles, the
// stroke fonts, the network and its styles, the browser UI. Below every other host library, so a
// stage that only needs a data file does not depend on the stage that owns another one.
#pragma once
#include <string>

namespace paths {

// The folder holding profiles/, data/, models/ and web/: $PENSCRIPT_DATA, else the source tree.
std::string data_dir();

}  // namespace paths

// penscript train and penscript adapt: they need libtorch, which only the penscript-torch helper
// links (src/synth/rnn/torch_helper.h), so that every other command starts in milliseconds instead
// of loading 289 shared libraries. Each execs the helper with the whole command line: its options,
// --help, Ctrl-C and exit code are the helper's. In the build when the network is
// (PENSCRIPT_TORCH).
#ifdef PENSCRIPT_RNN_HAVE_CORPUS
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <vector>

#include "command.h"
#include "synth/rnn/torch_helper.h"
#include "torch_commands.h"

namespace {

int exec_helper(int argc, char** argv) {
  std::string helper;
  try {
    helper = synth::rnn::torch_helper_path();
  } catch (const std::exception& e) {
    std::cerr << "penscript " << argv[1] << ": " << e.what() << "\n";
    return 127;
  }
  // argv[0] stays as the user typed it, so the helper's usage lines name `penscript train`.
  std::vector<char*> args(argv, argv + argc);
  args.push_back(nullptr);
  ::execv(helper.c_str(), args.data());
  std::cerr << "penscript " << argv[1] << ": cannot run " << helper << ": " << std::strerror(errno)
            << "\n";
  return 127;
}

const app::ForwardedRegistration kTrain{{"train", app::kTrainDescription, exec_helper}};
const app::ForwardedRegistration kAdapt{{"adapt", app::kAdaptDescription, exec_helper}};

}  // namespace

#endif  // PENSCRIPT_RNN_HAVE_CORPUS

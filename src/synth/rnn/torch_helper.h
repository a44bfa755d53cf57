// The penscript-torch helper: the one executable that links libtorch (apps/penscript/torch). Every
// other command starts without libtorch's 289 shared libraries (about 1.4 s and 166 MB before
// main); what trains the network runs in the helper: `penscript train` and `penscript adapt` exec
// it with their arguments, and the web server's Adapt button runs it as a child process
// (adapt_process.h), which also keeps a crash or the memory of training out of the server.
#pragma once
#include <string>

namespace synth::rnn {

// The helper's file name, installed beside penscript.
inline constexpr const char* kTorchHelperName = "penscript-torch";

// The helper to run: $PENSCRIPT_TORCH_HELPER when set, else penscript-torch beside the running
// executable, else the one this build made (for test binaries in subfolders of the build). Throws
// std::runtime_error, saying where it looked and how to build it, when none is executable.
std::string torch_helper_path();

}  // namespace synth::rnn

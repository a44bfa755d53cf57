#include "synth/rnn/torch_helper.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace synth::rnn {
namespace {

bool executable(const std::string& path) {
  return !path.empty() && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::string torch_helper_path() {
  if (const char* env = std::getenv("PENSCRIPT_TORCH_HELPER"); env && *env) {
    if (executable(env)) return env;
    throw std::runtime_error(std::string("PENSCRIPT_TORCH_HELPER names ") + env +
                             ", which is not an executable");
  }
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string beside = ec ? "" : (self.parent_path() / kTorchHelperName).string();
  if (executable(beside)) return beside;
  // Only this build's: an installed penscript finds the helper beside itself.
  if (executable(PENSCRIPT_TORCH_HELPER_BUILT)) return PENSCRIPT_TORCH_HELPER_BUILT;
  throw std::runtime_error(std::string("training the network needs ") + kTorchHelperName +
                           ", the part of penscript that links libtorch, and there is none " +
                           (beside.empty() ? std::string("beside this program") : "at " + beside) +
                           ": build penscript with -DPENSCRIPT_TORCH=ON (libtorch-dev), which "
                           "builds it beside penscript");
}

}  // namespace synth::rnn

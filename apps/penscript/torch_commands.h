// The commands that need libtorch and so run in the penscript-torch helper (torch/cmd_*.cpp):
// their descriptions, shared with cmd_torch.cpp, which lists them in `penscript --help`.
#pragma once

namespace app {

inline constexpr const char* kTrainDescription =
    "train the handwriting network on a corpus (checkpoints every few minutes; --resume)";
inline constexpr const char* kAdaptDescription =
    "post-train the handwriting network on a writer's lines (a style for --style)";

}  // namespace app

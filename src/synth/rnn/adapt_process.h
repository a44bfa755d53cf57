// adapt_style() (adapt.h) in a child process: the penscript-torch helper (torch_helper.h), for a
// process that does not link libtorch, the web server's Adapt button. The same contract as
// adapt_style(): `progress` after every step, `cancel` stops at the next step and keeps the best so
// far, the style file is written whole or not at all (the helper writes it as adapt_style() does,
// to a temporary name renamed into place, so even a helper killed mid-write leaves the old file),
// and the same exceptions. Besides: the helper's memory (libtorch, the network's gradients) is
// returned when it ends, and a crash of the training ends the run with an error, not the server.
#pragma once
#include <atomic>
#include <functional>
#include <vector>

#include "synth/rnn/adapt.h"

namespace synth::rnn {

// Runs `penscript-torch adapt-job` with the request on its standard input and reads its answers
// (adapt_wire.h). The child inherits the calling thread's nice value (a run below the server's
// other threads stays below them) and no file descriptor but its standard streams. Throws
// std::runtime_error when the helper is missing (torch_helper_path()) or ends without a result.
AdaptResult adapt_in_helper(const AdaptOptions& options, const std::vector<StyleSample>& samples,
                            const std::function<void(const AdaptProgress&)>& progress = {},
                            const std::atomic<bool>* cancel = nullptr);

}  // namespace synth::rnn

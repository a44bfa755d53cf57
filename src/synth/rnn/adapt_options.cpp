// The names of what post-training changes (adapt.h). Here, not in adapt.cpp, because the web server
// and `penscript adapt` read them without libtorch in the process.
#include <stdexcept>

#include "synth/rnn/adapt.h"

namespace synth::rnn {

Trainable parse_trainable(const std::string& name) {
  if (name == "output") return Trainable::output;
  if (name == "top") return Trainable::top;
  if (name == "all") return Trainable::all;
  if (name == "style") return Trainable::style;
  throw std::invalid_argument("unknown part to train '" + name + "': output, top, all or style");
}

std::string trainable_name(Trainable t) {
  switch (t) {
    case Trainable::output:
      return "output";
    case Trainable::top:
      return "top";
    case Trainable::all:
      return "all";
    case Trainable::style:
      return "style";
  }
  return "?";
}

}  // namespace synth::rnn

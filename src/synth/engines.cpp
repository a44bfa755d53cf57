// The registry of handwriting engines. Each engine lives in its own folder and library; the build
// tells this file which ones exist (PENSCRIPT_HAVE_*), so a build without libtorch still has
// `font`.
#include <sstream>

#include "synth/engine.h"
#ifdef PENSCRIPT_HAVE_FONT
#include "synth/font/font_engine.h"
#endif
#ifdef PENSCRIPT_HAVE_RNN
#include "synth/rnn/rnn_engine.h"
#endif

namespace synth {

std::vector<std::string> engine_names() {
  std::vector<std::string> names;
#ifdef PENSCRIPT_HAVE_FONT
  names.push_back("font");
#endif
#ifdef PENSCRIPT_HAVE_RNN
  names.push_back("rnn");
#endif
  return names;
}

std::string default_engine_name() {
#if defined(PENSCRIPT_HAVE_RNN) && defined(PENSCRIPT_RNN_IS_DEFAULT)
  return "rnn";
#else
  return "font";
#endif
}

std::unique_ptr<Engine> make_engine(const std::string& name) {
#ifdef PENSCRIPT_HAVE_FONT
  if (name == "font") return font::make_font_engine();
#endif
#ifdef PENSCRIPT_HAVE_RNN
  if (name == "rnn") return rnn::make_rnn_engine();
#endif
  std::ostringstream msg;
  msg << "unknown handwriting engine '" << name << "'; this build has:";
  for (const std::string& n : engine_names()) msg << " " << n;
  throw std::invalid_argument(msg.str());
}

}  // namespace synth

#include "engine_options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace app {

namespace {

// Below half a millimetre no pen writes legibly; above 50 mm a letter outgrows an A5 line.
constexpr double kMinXHeightMm = 0.5, kMaxXHeightMm = 50;
constexpr double kMinTemperature = 0, kMaxTemperature = 3;

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void add_engine_options(CLI::App& app, EngineArgs& args, unsigned which) {
  synth::Options& o = args.options;
  if (which & kEngineName) {
    app.add_option("--engine", args.engine,
                   "handwriting engine: font or rnn (default: " +
                       (args.engine.empty() ? synth::default_engine_name() : args.engine) + ")");
  }
  if (which & kEngineSeed) {
    app.add_option("--seed", o.seed, "same seed, same ink")->capture_default_str();
  }
  if (which & kEngineStyle) {
    app.add_option("--style", o.style,
                   "font: a font name, writer=N, random, or FONT,writer=N; rnn: a style "
                   "(penscript adapt) or an ink JSON file to prime with");
  }
  if (which & kEngineWriter) {
    app.add_option(
        "--writer", o.writer,
        "rnn, a network with style inputs: random (a writer drawn by --writer-seed) or a "
        "training writer's number (UNIPEN corpus writer N)");
    app.add_option("--writer-seed", o.writer_seed, "which random writer")->capture_default_str();
  }
  if (which & kEngineBias) {
    app.add_option("--bias", o.bias, "neatness: 0 wild, higher neater (" + number(o.bias) + ")")
        ->check(CLI::NonNegativeNumber);
  }
  if (which & kEngineTemperature) {
    app.add_option(
           "--temperature", o.temperature,
           "rnn: sampling noise after the bias, 0 = the means (" + number(o.temperature) + ")")
        ->check(CLI::Range(kMinTemperature, kMaxTemperature));
  }
  if (which & kEngineXHeight) {
    CLI::Option* x_height = app.add_option(
        "--x-height", o.x_height_mm,
        "height of a lowercase x in mm; everything scales with it (" + number(o.x_height_mm) + ")");
    x_height->check(CLI::Range(kMinXHeightMm, kMaxXHeightMm));
    // The old spelling, kept working and out of --help (an `excludes` would show in the help).
    app.add_option("--size", o.x_height_mm, "")
        ->group("")
        ->check(CLI::Range(kMinXHeightMm, kMaxXHeightMm));
  }
}

synth::Options engine_options(const EngineArgs& args) {
  const synth::Options& o = args.options;
  // CLI11 checks the options as given; these hold for values a command set itself.
  if (!(o.x_height_mm >= kMinXHeightMm && o.x_height_mm <= kMaxXHeightMm)) {
    throw std::invalid_argument("--x-height must be from " + number(kMinXHeightMm) + " to " +
                                number(kMaxXHeightMm) + " mm, not " + number(o.x_height_mm));
  }
  if (!(o.bias >= 0))
    throw std::invalid_argument("--bias must be 0 or more, not " + number(o.bias));
  if (!(o.temperature >= kMinTemperature && o.temperature <= kMaxTemperature)) {
    throw std::invalid_argument("--temperature must be from " + number(kMinTemperature) + " to " +
                                number(kMaxTemperature) + ", not " + number(o.temperature));
  }
  return o;
}

bool x_height_given(const CLI::App& app) {
  return app.count("--x-height") + app.count("--size") > 0;
}

std::string engine_name(const EngineArgs& args) {
  return args.engine.empty() ? synth::default_engine_name() : args.engine;
}

}  // namespace app

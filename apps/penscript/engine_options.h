// The handwriting engine's options, declared once for every command that writes: --engine, --seed,
// --style, --writer, --bias, --temperature and --x-height, with the same names, help and checks
// everywhere.
// --size, the old name of --x-height, still works but is not listed, so existing scripts run on.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "synth/engine.h"

namespace app {

struct EngineArgs {
  std::string engine;      // "" = synth::default_engine_name()
  synth::Options options;  // its defaults are the library's
};

// Which engine options a command offers (a command may have its own for the rest).
enum EngineOption : unsigned {
  kEngineName = 1u << 0,
  kEngineSeed = 1u << 1,
  kEngineStyle = 1u << 2,
  kEngineBias = 1u << 3,
  kEngineTemperature = 1u << 4,
  kEngineXHeight = 1u << 5,
  kEngineWriter = 1u << 6,  // --writer, --writer-seed: a network with style inputs
  kAllEngineOptions = (1u << 7) - 1,
};

// Adds the options to `app`, bound to `args` (set its fields first for other defaults).
void add_engine_options(CLI::App& app, EngineArgs& args, unsigned which = kAllEngineOptions);

// The parsed values as the library takes them. Throws std::invalid_argument naming the option
// when a value is out of range.
synth::Options engine_options(const EngineArgs& args);

// Whether --x-height (or its old spelling) was given.
bool x_height_given(const CLI::App& app);

// The engine to make: --engine, else the build's default.
std::string engine_name(const EngineArgs& args);

}  // namespace app

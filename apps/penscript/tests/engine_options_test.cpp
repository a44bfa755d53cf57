#include "engine_options.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

// Parses `args` (without the program name) into a fresh app with every engine option.
app::EngineArgs parse(std::vector<std::string> args) {
  CLI::App cli;
  app::EngineArgs e;
  app::add_engine_options(cli, e);
  std::reverse(args.begin(), args.end());  // CLI11 takes the vector back to front
  cli.parse(args);
  return e;
}

TEST(EngineOptions, DefaultsAreTheLibrarys) {
  const synth::Options o = app::engine_options(parse({}));
  const synth::Options library;
  EXPECT_EQ(o.x_height_mm, library.x_height_mm);
  EXPECT_EQ(o.bias, library.bias);
  EXPECT_EQ(o.temperature, library.temperature);
  EXPECT_EQ(o.seed, library.seed);
  EXPECT_EQ(o.style, library.style);
}

TEST(EngineOptions, EveryOptionReachesTheLibrarysStruct) {
  const app::EngineArgs e = parse({"--engine", "font", "--seed", "7", "--style", "writer=3",
                                   "--bias", "1.5", "--temperature", "0.5", "--x-height", "4"});
  const synth::Options o = app::engine_options(e);
  EXPECT_EQ(app::engine_name(e), "font");
  EXPECT_EQ(o.seed, 7u);
  EXPECT_EQ(o.style, "writer=3");
  EXPECT_DOUBLE_EQ(o.bias, 1.5);
  EXPECT_DOUBLE_EQ(o.temperature, 0.5);
  EXPECT_DOUBLE_EQ(o.x_height_mm, 4);
}

TEST(EngineOptions, TheOldSpellingStillWorksButIsNotListed) {
  EXPECT_DOUBLE_EQ(app::engine_options(parse({"--size", "3.5"})).x_height_mm, 3.5);
  CLI::App cli;
  app::EngineArgs e;
  app::add_engine_options(cli, e);
  const std::string help = cli.help();
  EXPECT_NE(help.find("--x-height"), std::string::npos);
  EXPECT_EQ(help.find("--size"), std::string::npos);
  EXPECT_EQ(help.find("Excludes"), std::string::npos);
}

TEST(EngineOptions, OutOfRangeValuesAreRefused) {
  EXPECT_THROW(parse({"--x-height", "0"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--size", "80"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--bias", "-1"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--temperature", "4"}), CLI::ValidationError);
  app::EngineArgs set_by_a_command;
  set_by_a_command.options.x_height_mm = 0.1;
  EXPECT_THROW(app::engine_options(set_by_a_command), std::invalid_argument);
}

TEST(EngineOptions, ACommandOffersOnlyWhatItAsksFor) {
  CLI::App cli;
  app::EngineArgs e;
  app::add_engine_options(cli, e, app::kEngineXHeight | app::kEngineBias);
  std::vector<std::string> args = {"1", "--bias"};  // back to front: --bias 1
  cli.parse(args);
  EXPECT_DOUBLE_EQ(e.options.bias, 1);
  std::vector<std::string> engine = {"font", "--engine"};
  EXPECT_THROW(cli.parse(engine), CLI::ExtrasError);
}

}  // namespace

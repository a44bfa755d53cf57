// Each subcommand of `penscript` lives in its own cmd_*.cpp and registers itself here with a static
// CommandRegistration, so adding a command never touches another command's file.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace app {

struct Command {
  std::string name;
  std::string description;
  // Adds the subcommand's options to `sub` and returns the function that runs it (its exit code).
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

std::vector<Command>& commands();

struct CommandRegistration {
  explicit CommandRegistration(Command c) { commands().push_back(std::move(c)); }
};

// A command whose code is in another program (cmd_torch.cpp: train and adapt, in the
// penscript-torch helper). main() hands it the whole command line before parsing anything, so its
// options and --help are the other program's; here it is only listed in `penscript --help`.
struct ForwardedCommand {
  std::string name;
  std::string description;
  std::function<int(int argc, char** argv)> run;  // argv[1] is `name`
};

std::vector<ForwardedCommand>& forwarded_commands();

struct ForwardedRegistration {
  explicit ForwardedRegistration(ForwardedCommand c) {
    forwarded_commands().push_back(std::move(c));
  }
};

}  // namespace app

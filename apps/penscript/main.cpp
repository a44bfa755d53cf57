// penscript: one command with subcommands (vm, write, synth, corpus, train, serve, bench, ...).
#include <algorithm>
#include <exception>
#include <iostream>
#include <map>

#include "command.h"

namespace app {
std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}
std::vector<ForwardedCommand>& forwarded_commands() {
  static std::vector<ForwardedCommand> all;
  return all;
}
}  // namespace app

int main(int argc, char** argv) {
  for (const app::ForwardedCommand& f : app::forwarded_commands())
    if (argc > 1 && f.name == argv[1]) return f.run(argc, argv);
  CLI::App cli{"penscript: realistic handwriting on a $56 robotic pen machine"};
  cli.set_version_flag("--version", std::string("penscript ") + PENSCRIPT_VERSION);
  cli.require_subcommand(1);
  auto& cmds = app::commands();
  for (const app::ForwardedCommand& f : app::forwarded_commands())  // listed, never run from here
    cmds.push_back({f.name, f.description, [](CLI::App&) { return [] { return 2; }; }});
  std::sort(cmds.begin(), cmds.end(), [](auto& a, auto& b) { return a.name < b.name; });
  std::map<CLI::App*, std::function<int()>> runners;
  for (auto& c : cmds) {
    CLI::App* sub = cli.add_subcommand(c.name, c.description);
    runners[sub] = c.setup(*sub);
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  for (auto& [sub, run] : runners) {
    if (sub->parsed()) {
      try {
        return run();
      } catch (const std::exception& e) {
        std::cerr << "penscript " << sub->get_name() << ": " << e.what() << "\n";
        return 1;
      }
    }
  }
  return 2;
}

// tfstudio: the GUI, or one of the subcommands of commands.h (render, bench, probe,
// export-paraview, info). Exit codes follow docs/contract.md §4: 0 success, 2 bad input, 3 no
// usable OpenGL 4.5, 1 anything else.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string_view>
#include <vector>

#include "app/commands.h"
#include "renderer/core/error.h"

namespace {

using namespace tfs;
using namespace tfs::app;

bool isSubcommand(std::string_view word) {
  for (const CommandEntry& c : kCommands) {
    if (word == c.name) {
      return true;
    }
  }
  return word == "help";
}

int run(int argc, char** argv) {
  if (argc < 2 || !isSubcommand(argv[1])) {
    return runGuiCommand(argc, argv);
  }
  CLI::App cli{"TF Studio: direct volume rendering with an exact emission-absorption ray caster"};
  cli.require_subcommand(1);
  std::vector<Command> commands;
  for (const CommandEntry& c : kCommands) {
    commands.push_back(c.add(cli));
  }
  if (std::string_view(argv[1]) == "help") {
    std::cout << cli.help();
    return kExitOk;
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return kExitBadInput;
  }
  try {
    for (const Command& c : commands) {
      if (c.app->parsed()) {
        return c.run();
      }
    }
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const GlUnavailableError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitNoGl;
  } catch (const std::bad_alloc&) {
    // Every command checks what it can before it allocates; this is the rest (no flag named, as
    // not every command has --size).
    std::cerr << "error: out of memory (a smaller image or a smaller volume fits)\n";
    return kExitOther;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitOther;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {
    std::fputs("error: unexpected failure\n", stderr);
    return kExitOther;
  }
}

// rhap: predictive whole-body motion planning among people — command-line entry point.
#include <exception>
#include <iostream>
#include <vector>

#include "commands.h"
#include "rhap/core/error.h"

int main(int argc, char** argv) {
  CLI::App root{"rhap — predictive whole-body motion planning among people"};
  root.require_subcommand(1);
  // Every option's --help line shows its default (subcommands inherit this).
  root.option_defaults()->always_capture_default();
  // Nested commands (bench predict) come before their parent so the dispatch finds them first.
  const rhap::cli::Command bench = rhap::cli::add_bench(root);
  std::vector<rhap::cli::Command> commands = {
      rhap::cli::add_bench_cycle(root),   rhap::cli::add_bench_perceive(root),
      rhap::cli::add_bench_predict(root), rhap::cli::add_demo(root),
      rhap::cli::add_edt(root),           rhap::cli::add_field(root),
      rhap::cli::add_plan(root),          bench,
      rhap::cli::add_predict(root),       rhap::cli::add_dataset(root),
      rhap::cli::add_goals(root),         rhap::cli::add_sim(root),
      rhap::cli::add_sweep(root),         rhap::cli::add_perceive(root),
      rhap::cli::add_config(root),        rhap::cli::add_robot(root),
  };
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = root.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    for (const auto& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    return 2;
  } catch (const rhap::Error& e) {
    std::cerr << "rhap: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rhap: internal error: " << e.what() << "\n";
    return 1;
  }
}

// rhap: predictive whole-body motion planning among people — command-line entry point.
#include <cmath>
#include <exception>
#include <iostream>
#include <vector>

#include "commands.h"
#include "rhap/core/error.h"
#include "rhap/core/memory_limit.h"

int main(int argc, char** argv) {
  CLI::App root{"rhap — predictive whole-body motion planning among people"};
  root.require_subcommand(1);
  // Every option's --help line shows its default (subcommands inherit this).
  root.option_defaults()->always_capture_default();
  // The process-wide memory limit (before the command: rhap --max-memory-gib 16 sim …).
  double max_memory_gib = static_cast<double>(rhap::kDefaultMemoryLimitBytes) / (1ull << 30);
  root.add_option("--max-memory-gib", max_memory_gib,
                  "memory limit in GiB: work whose grids, images and arrays would need more in "
                  "total is refused before it starts")
      ->default_val(max_memory_gib);
  // Nested commands (bench predict) come before their parent so the dispatch finds them first.
  const rhap::cli::Command bench = rhap::cli::add_bench(root);
  std::vector<rhap::cli::Command> commands = {
      rhap::cli::add_bench_cycle(root),
      rhap::cli::add_bench_soak(root),
      rhap::cli::add_bench_perceive(root),
      rhap::cli::add_bench_predict(root),
      rhap::cli::add_demo(root),
      rhap::cli::add_edt(root),
      rhap::cli::add_field(root),
      rhap::cli::add_plan(root),
      bench,
      rhap::cli::add_predict(root),
      rhap::cli::add_dataset(root),
      rhap::cli::add_goals(root),
      rhap::cli::add_sim(root),
      rhap::cli::add_sweep(root),
      rhap::cli::add_perceive(root),
      rhap::cli::add_config(root),
      rhap::cli::add_robot(root),
  };
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = root.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    rhap::check(std::isfinite(max_memory_gib) && max_memory_gib > 0 && max_memory_gib <= 1 << 20,
                "--max-memory-gib",
                "is " + rhap::format_number(max_memory_gib) + "; it must lie in (0, 1048576] GiB");
    rhap::set_memory_limit_bytes(static_cast<uint64_t>(max_memory_gib * (1ull << 30)));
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

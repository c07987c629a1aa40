#pragma once
// Every subcommand registers itself on the root CLI11 app; main() dispatches and maps errors to
// exit codes: 0 success, 2 bad input (rhap::Error, CLI parse errors), 1 internal failure.
#include <CLI/CLI.hpp>
#include <functional>

namespace rhap::cli {

// Registers a subcommand; the returned callback runs it (after parsing) and returns an exit code.
using Runner = std::function<int()>;
struct Command {
  CLI::App* app;
  Runner run;
};

Command add_edt(CLI::App& root);
Command add_field(CLI::App& root);
Command add_bench(CLI::App& root);
// Adds `predict` under the `bench` subcommand (call after add_bench; dispatch it before bench).
Command add_bench_predict(CLI::App& root);
// Adds `perceive` under `bench` (same rules as add_bench_predict).
Command add_bench_perceive(CLI::App& root);
// Adds `cycle` under `bench` (same rules as add_bench_predict).
Command add_bench_cycle(CLI::App& root);
// Adds `soak` under `bench` (same rules as add_bench_predict).
Command add_bench_soak(CLI::App& root);
Command add_demo(CLI::App& root);
Command add_plan(CLI::App& root);
Command add_predict(CLI::App& root);
Command add_dataset(CLI::App& root);
Command add_goals(CLI::App& root);
Command add_sim(CLI::App& root);
Command add_sweep(CLI::App& root);
Command add_perceive(CLI::App& root);
Command add_config(CLI::App& root);
// `robot spherize` (the returned command is the spherize subcommand).
Command add_robot(CLI::App& root);

}  // namespace rhap::cli

// rhap config defaults [SECTION]
// Every tunable parameter with its default and documentation, as the YAML that `--config FILE`
// reads (rhap plan: planner; rhap predict eval: predictor; rhap sim: receding_horizon and
// predictor). A file lists only what it changes.
#include <iostream>

#include "commands.h"
#include "config_sections.h"
#include "rhap/core/error.h"
#include "rhap/io/params_yaml.h"

namespace rhap::cli {

std::vector<std::string> config_section_names() {
  return {"planner", "receding_horizon", "predictor"};
}

std::string config_section_yaml(const std::string& name) {
  if (name == "planner")
    return io::params_to_yaml(
        "planner", to_tree(planning::PlannerParams{}),
        "planning::PlannerParams (rhap plan: applied over --preset; a preset sets qc, obstacle, "
        "check_inter, limit_threshold and lm)");
  if (name == "predictor")
    return io::params_to_yaml("predictor", to_tree(prediction::GpPredictorParams{}),
                              "prediction::GpPredictorParams (rhap predict eval: rhap and its "
                              "ablations; applied over --preset, before the single options)");
  if (name == "receding_horizon")
    return io::params_to_yaml("receding_horizon", to_tree(planning::RecedingHorizonParams{}),
                              "planning::RecedingHorizonParams (rhap sim: applied last over the "
                              "closed loop's settings, its planner included)");
  throw Error("rhap config defaults: unknown section '" + name +
              "'; use planner, receding_horizon or predictor");
}

Command add_config(CLI::App& root) {
  auto section = std::make_shared<std::string>();
  CLI::App* app = root.add_subcommand("config", "Parameters and their defaults");
  CLI::App* defaults = app->add_subcommand(
      "defaults", "Print every parameter with its default and documentation as YAML");
  defaults->add_option("section", *section,
                       "planner, receding_horizon or predictor (default: all)");
  app->require_subcommand(1);
  return {app, [section] {
            std::vector<std::string> names = config_section_names();
            if (!section->empty()) names = {*section};
            for (size_t i = 0; i < names.size(); ++i)
              std::cout << (i ? "\n" : "") << config_section_yaml(names[i]);
            return 0;
          }};
}

}  // namespace rhap::cli

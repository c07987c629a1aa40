// rhap config defaults [SECTION]
// Every tunable parameter with its default and documentation, as the YAML that `--config FILE`
// reads (rhap plan: planner; rhap predict eval: predictor; rhap sim: receding_horizon, predictor,
// composite, tracks, walkers, perception, static_map). A file lists only what it changes.
#include <iostream>

#include "commands.h"
#include "config_sections.h"
#include "rhap/core/error.h"
#include "rhap/io/params_yaml.h"

namespace rhap::cli {

std::vector<std::string> config_section_names() {
  return {"planner", "receding_horizon", "predictor",  "composite",
          "tracks",  "walkers",          "perception", "static_map"};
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
  if (name == "composite")
    return io::params_to_yaml("composite", to_tree(distance::CompositeParams{}),
                              "distance::CompositeParams (rhap sim: the predicted fields; applied "
                              "last, over --person-radius and --radius-growth)");
  if (name == "tracks")
    return io::params_to_yaml("tracks", to_tree(prediction::TrackParams{}),
                              "prediction::TrackParams (rhap sim: the pipeline's person tracks)");
  if (name == "walkers")
    return io::params_to_yaml("walkers", to_tree(sim::WalkerParams{}),
                              "sim::WalkerParams (rhap sim: the simulated people; applied last, "
                              "over --people and --yield-distance)");
  if (name == "perception")
    return io::params_to_yaml("perception", to_tree(perception::PersonPerceptionParams{}),
                              "perception::PersonPerceptionParams (rhap sim --sensing rgbd; "
                              "applied last, over --detect-every)");
  if (name == "static_map")
    return io::params_to_yaml("static_map", to_tree(perception::StaticMapParams{}),
                              "perception::StaticMapParams but its geometry, which is the "
                              "scene's (rhap sim --sensing rgbd)");
  std::string names;
  for (const std::string& n : config_section_names()) names += (names.empty() ? "" : ", ") + n;
  throw Error("rhap config defaults: unknown section '" + name + "'; use one of " + names);
}

Command add_config(CLI::App& root) {
  auto section = std::make_shared<std::string>();
  CLI::App* app = root.add_subcommand("config", "Parameters and their defaults");
  CLI::App* defaults = app->add_subcommand(
      "defaults", "Print every parameter with its default and documentation as YAML");
  defaults->add_option("section", *section,
                       "planner, receding_horizon, predictor, composite, tracks, walkers, "
                       "perception or static_map (default: all)");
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

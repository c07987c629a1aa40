#pragma once
// The sections `--config FILE` reads and `rhap config defaults` prints.
#include <string>
#include <vector>

#include "rhap/core/params.h"
#include "rhap/distance/predicted_people.h"
#include "rhap/io/params_yaml.h"
#include "rhap/perception/person_perception.h"
#include "rhap/perception/static_map.h"
#include "rhap/planning/planner.h"
#include "rhap/planning/receding_horizon.h"
#include "rhap/prediction/gp_predictor.h"
#include "rhap/prediction/tracks.h"
#include "rhap/sim/walkers.h"

namespace rhap::cli {

std::vector<std::string> config_section_names();
// A section's defaults as YAML; rhap::Error for an unknown name.
std::string config_section_yaml(const std::string& name);

// Applies `section` of the config file at `path` (if the file has it) onto *params; rhap::Error
// names the file and key for anything it does not know.
template <class P>
void apply_config(const std::string& path, const std::string& section, P* params) {
  if (path.empty()) return;
  const auto sections = io::read_params_yaml(path, config_section_names());
  from_tree(io::params_section(sections, section), params, path + ": " + section);
}

}  // namespace rhap::cli

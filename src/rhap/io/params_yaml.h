#pragma once
// Parameter trees (core/params.h) as YAML: a config file holds one map per section,
//   planner:            # planning::PlannerParams
//     qc: 0.001
//     lm: {max_iterations: 50}
//   predictor:          # prediction::GpPredictorParams
//     hypotheses: {none_prior: 0.5}
// Only the keys given change a default; unknown sections and keys are refused, naming the file
// and the key path. Writing gives every key with its documentation as a comment.
#include <string>
#include <vector>

#include "rhap/core/params.h"

namespace rhap::io {

// The file's top-level sections. Throws rhap::Error naming the file: missing, malformed, not a
// map of maps, a section outside `allowed`, a complex key, a key given twice, or a value that is
// neither a scalar nor a list of scalars.
std::vector<std::pair<std::string, ParamTree>> read_params_yaml(
    const std::string& path, const std::vector<std::string>& allowed);
// One section (a tree with no entries when the file does not have it).
ParamTree params_section(const std::vector<std::pair<std::string, ParamTree>>& sections,
                         const std::string& name);
// `name:` and the tree below it, indented, each key with its doc as a comment.
std::string params_to_yaml(const std::string& name, const ParamTree& tree,
                           const std::string& doc = {});

}  // namespace rhap::io

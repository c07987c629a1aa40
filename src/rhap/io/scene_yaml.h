#pragma once
// read_scene on an already loaded YAML node (for files that embed scene solids, e.g. scenarios);
// `path` names the file in messages and resolves relative paths.
#include <yaml-cpp/yaml.h>
#include <string>

#include "rhap/io/scene.h"

namespace rhap::io {

Scene read_scene_node(const YAML::Node& root, const std::string& path);

}  // namespace rhap::io

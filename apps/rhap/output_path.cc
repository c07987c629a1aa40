#include "output_path.h"

#include <unistd.h>

#include <filesystem>

#include "rhap/core/error.h"

namespace rhap::cli {

void check_output_folder(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  namespace fs = std::filesystem;
  const fs::path folder =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::error_code ec;
  check(fs::is_directory(folder, ec), option,
        "cannot write '" + path + "': the folder '" + folder.string() + "' does not exist");
  check(!fs::is_directory(fs::path(path), ec), option,
        "cannot write '" + path + "': it is a folder; give a file name");
  check(::access(folder.c_str(), W_OK) == 0, option,
        "cannot write '" + path + "': the folder '" + folder.string() + "' is not writable");
}

namespace {

// The same file: equal names, or an existing file reached by both (links, "./a" and "a").
bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  if (fs::path(a).lexically_normal() == fs::path(b).lexically_normal()) return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

}  // namespace

void check_not_input(const std::string& output, const std::string& option,
                     const std::vector<std::pair<std::string, std::string>>& inputs) {
  if (output.empty()) return;
  for (const auto& [input_option, input] : inputs) {
    if (input.empty()) continue;
    check(!same_file(output, input), option,
          "'" + output + "' is also the input " + input_option +
              "; this command does not write over its input: give another output name");
  }
}

void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i)
    for (size_t j = i + 1; j < outputs.size(); ++j) {
      if (outputs[i].second.empty() || outputs[j].second.empty()) continue;
      check(!same_file(outputs[i].second, outputs[j].second), outputs[j].first,
            "'" + outputs[j].second + "' is also the output of " + outputs[i].first +
                "; give each output its own name");
    }
}

}  // namespace rhap::cli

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

}  // namespace rhap::cli

#pragma once
// Output paths are checked before a command starts its work: a run of many minutes must not end
// in "cannot write". The folder of the file (the current one for a bare name) must exist and be
// writable; otherwise rhap::Error names the option, the path and what is wrong.
#include <string>

namespace rhap::cli {

// Nothing to check for an empty path (the output was not asked for).
void check_output_folder(const std::string& path, const std::string& option);

}  // namespace rhap::cli

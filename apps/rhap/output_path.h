#pragma once
// Output paths are checked before a command starts its work: a run of many minutes must not end
// in "cannot write". The folder of the file (the current one for a bare name) must exist and be
// writable; otherwise rhap::Error names the option, the path and what is wrong.
#include <string>
#include <utility>
#include <vector>

namespace rhap::cli {

// Nothing to check for an empty path (the output was not asked for).
void check_output_folder(const std::string& path, const std::string& option);

// A command does not write over what it reads: rhap::Error when `output` is the same file as one
// of `inputs` ((option, path) pairs; empty paths and files that do not exist are skipped).
// Commands that transform a file in place (rhap edt IN OUT with IN = OUT) do not call this: they
// read the input fully before the output is written.
void check_not_input(const std::string& output, const std::string& option,
                     const std::vector<std::pair<std::string, std::string>>& inputs);

// rhap::Error when two of the (option, path) outputs name the same file (empty paths skipped).
void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

}  // namespace rhap::cli

#include "rhap/io/output_files.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "rhap/core/error.h"

namespace rhap::io {

namespace fs = std::filesystem;

namespace {

std::atomic<uint64_t> g_counter{0};  // temporaries of one process differ by this

fs::path folder_of(const std::string& target) {
  const fs::path parent = fs::path(target).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

void remove_quietly(const std::string& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

}  // namespace

std::string temporary_prefix(const std::string& target) {
  const fs::path p(target);
  std::string name(1, '.');
  name.append(p.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  name.push_back('-');
  return (p.parent_path() / name).string();
}

OutputFiles::~OutputFiles() {
  if (!committed_) discard();
}

std::string OutputFiles::add(const std::string& target) {
  check(!target.empty(), "output", "an empty file name");
  check(!committed_, target, "added to a set of output files already committed");
  std::error_code ec;
  for (const auto& [t, temp] : files_) {
    check(!(t == target || (fs::exists(t, ec) && fs::equivalent(t, target, ec))), target,
          "is given as two outputs of one command; give each output its own name");
  }
  const fs::path folder = folder_of(target);
  check(fs::is_directory(folder, ec), target,
        "cannot open for writing (cannot write into '" + folder.string() +
            "': the folder does not exist)");
  check(!fs::is_directory(target, ec), target,
        "cannot open for writing: it is a folder; give a file name");
  const std::string temp = temporary_prefix(target) + std::to_string(g_counter++);
  files_.emplace_back(target, temp);
  return temp;
}

void OutputFiles::commit() {
  check(!committed_, "output files", "committed twice");
  std::error_code ec;
  for (const auto& [target, temp] : files_) {
    if (!fs::is_regular_file(temp, ec)) {
      const std::string message = target + ": was not written (no temporary file '" + temp + "')";
      discard();
      throw Error(message);
    }
  }
  for (size_t i = 0; i < files_.size(); ++i) {
    const std::string target = files_[i].first, temp = files_[i].second;  // copies: cleared below
    if (std::rename(temp.c_str(), target.c_str()) != 0) {
      const std::error_code why(errno, std::generic_category());
      for (size_t j = 0; j < i; ++j) remove_quietly(files_[j].first);  // all or none
      for (size_t j = i; j < files_.size(); ++j) remove_quietly(files_[j].second);
      files_.clear();
      throw Error(target + ": cannot rename the written file into place (" + why.message() +
                  "); no output of this command was kept");
    }
  }
  committed_ = true;
}

void OutputFiles::discard() {
  for (const auto& [target, temp] : files_) remove_quietly(temp);
  files_.clear();
}

std::vector<std::string> OutputFiles::targets() const {
  std::vector<std::string> out;
  for (const auto& [target, temp] : files_) out.push_back(target);
  return out;
}

void OutputFiles::rethrow_naming_target(const std::exception& e, const std::string& temp,
                                        const std::string& target) {
  if (dynamic_cast<const Error*>(&e) == nullptr) throw;  // not ours: as it was
  std::string text = e.what();
  for (size_t at = text.find(temp); at != std::string::npos; at = text.find(temp, at)) {
    text.replace(at, temp.size(), target);
    at += target.size();
  }
  throw Error(text);
}

}  // namespace rhap::io

#include "json_file.h"

#include <fstream>

#include "rhap/core/error.h"
#include "rhap/io/output_files.h"

namespace rhap::cli {

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream f(path);
  check(f.good(), path, "cannot open");
  try {
    return nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not JSON: " + e.what());
  }
}

void write_json_file(const std::string& path, const nlohmann::json& j, int indent) {
  io::write_file_atomically(path, [&](const std::string& temp) {
    std::ofstream f(temp);
    check(f.good(), path, "cannot open for writing");
    f << j.dump(indent) << "\n";
    f.close();
    check(f.good(), path, "write failed");
  });
}

}  // namespace rhap::cli

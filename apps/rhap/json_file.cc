#include "json_file.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "rhap/core/error.h"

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
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp);
    check(f.good(), path, "cannot open '" + tmp + "' for writing");
    f << j.dump(indent) << "\n";
    f.close();
    if (!f.good()) {
      std::remove(tmp.c_str());
      throw Error(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot rename '" + tmp + "' into place");
  }
}

}  // namespace rhap::cli

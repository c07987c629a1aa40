#include "peers/ceres_peer.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <vector>

namespace rhap::bench {
namespace {

namespace fs = std::filesystem;

// Where the plugin lives: beside the running program (the build tree), or, for an installed one
// (PREFIX/bin/rhap), in PREFIX/LIBDIR/rhap/.
std::vector<fs::path> plugin_candidates() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path dir = exe.parent_path();
  return {dir / "librhap_ceres_peer.so",
          dir.parent_path() / "lib" / "rhap" / "librhap_ceres_peer.so"};
}

}  // namespace

CeresPeerSolve ceres_peer(std::string* why) {
  static std::once_flag once;
  static CeresPeerSolve solve = nullptr;
  static std::string reason;
  std::call_once(once, [] {
    reason = "librhap_ceres_peer.so not found (rhap was built without Ceres)";
    for (const fs::path& p : plugin_candidates()) {
      std::error_code ec;
      if (!fs::exists(p, ec)) continue;
      void* handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        reason = std::string("cannot open ") + p.string() + ": " + dlerror();
        continue;
      }
      solve = reinterpret_cast<CeresPeerSolve>(dlsym(handle, "rhap_ceres_peer_solve"));
      if (solve) return;
      reason = p.string() + " has no rhap_ceres_peer_solve";
    }
  });
  if (!solve && why) *why = reason;
  return solve;
}

}  // namespace rhap::bench

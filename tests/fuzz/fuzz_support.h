#pragma once
// Shared pieces of the libFuzzer harnesses (docs/reliability.md, "Fuzzing"): the readers take
// paths, so each input is written to files in one private temporary folder per process; inputs that
// stand for several files are split at kFileBreak. Bad input must end as rhap::Error (the CLI's
// exit 2); anything else escaping a reader — another exception, a crash, a sanitizer report, a hang
// — is a finding.
#include <sys/time.h>
#include <unistd.h>

#include <csignal>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/core/memory_limit.h"

namespace rhap::fuzz {

// Separates the files of one input ("a.yaml" text, then the break, then "a.pgm" bytes).
inline constexpr std::string_view kFileBreak = "\n--8<--\n";

// This process's temporary folder (removed at exit). The memory limit is lowered to 16 MiB, far
// below libFuzzer's -rss_limit_mb: a size a reader checks is refused at once, a size it fails to
// check shows as an out-of-memory finding, and no valid but large input (a 2^27-voxel scene) takes
// the CPU budget below.
inline const std::filesystem::path& temp_dir() {
  static const std::filesystem::path dir = [] {
    set_memory_limit_bytes(16ull << 20);
    std::string tmpl = (std::filesystem::temp_directory_path() / "rhap-fuzz-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) std::abort();
    static const std::string keep = tmpl;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(keep, ec);
    });
    return std::filesystem::path(tmpl);
  }();
  return dir;
}

// Writes `bytes` to temp_dir()/name and returns its path.
inline std::string write_file(const std::string& name, std::string_view bytes) {
  const std::filesystem::path p = temp_dir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) std::abort();
  return p.string();
}

// The input split at kFileBreak into exactly `n` parts (missing ones empty; the last keeps the
// rest, breaks included).
inline std::vector<std::string_view> split(const uint8_t* data, size_t size, size_t n) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < n) {
    const size_t at = rest.find(kFileBreak);
    if (at == std::string_view::npos) break;
    parts.push_back(rest.substr(0, at));
    rest.remove_prefix(at + kFileBreak.size());
  }
  parts.push_back(rest);
  while (parts.size() < n) parts.emplace_back();
  return parts;
}

inline std::string_view text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A hang is an input that takes more than one second of this process's CPU time. (libFuzzer's
// -timeout counts wall-clock time, which a busy machine stretches; run.sh gives it a generous
// value as a backstop.) SIGPROF aborts the run, and libFuzzer keeps the input as a crash.
class CpuBudget {
 public:
  CpuBudget() {
    static const bool installed = [] {
      std::signal(SIGPROF, [](int) {
        static const char msg[] = "==rhap-fuzz== ERROR: input took more than 1 s of CPU time\n";
        (void)!write(2, msg, sizeof msg - 1);
        std::abort();
      });
      return true;
    }();
    (void)installed;
    set(1);
  }
  ~CpuBudget() { set(0); }
  CpuBudget(const CpuBudget&) = delete;
  CpuBudget& operator=(const CpuBudget&) = delete;

 private:
  static void set(long seconds) {
    itimerval t{};
    t.it_value.tv_sec = seconds;
    setitimer(ITIMER_PROF, &t, nullptr);
  }
};

}  // namespace rhap::fuzz

// Runs `body` within the CPU budget; rhap::Error is the expected answer to bad input, everything
// else propagates.
#define RHAP_FUZZ_EXPECT_ERRORS(body)    \
  try {                                  \
    const rhap::fuzz::CpuBudget budget_; \
    body;                                \
  } catch (const rhap::Error&) {         \
  }

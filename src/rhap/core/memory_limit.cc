#include "rhap/core/memory_limit.h"

#include <atomic>
#include <limits>
#include <sstream>

#include "rhap/core/error.h"

namespace rhap {
namespace {
std::atomic<uint64_t> g_limit{kDefaultMemoryLimitBytes};
}

uint64_t memory_limit_bytes() { return g_limit.load(); }
void set_memory_limit_bytes(uint64_t bytes) { g_limit.store(bytes); }

void check_allocation(uint64_t count, uint64_t element_bytes, const std::string& what) {
  const uint64_t limit = memory_limit_bytes();
  if (element_bytes != 0 && count > std::numeric_limits<uint64_t>::max() / element_bytes) {
    throw Error(what + ": size overflows 64 bits");
  }
  const uint64_t bytes = count * element_bytes;
  if (bytes > limit) {
    std::ostringstream os;
    os << what << ": needs " << bytes << " bytes (" << count << " elements of " << element_bytes
       << " B), more than the memory limit of " << limit
       << " bytes; shrink the grid or raise the limit (set_memory_limit_bytes / --max-memory-gib)";
    throw Error(os.str());
  }
}

}  // namespace rhap

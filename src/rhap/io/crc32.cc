#include "rhap/io/crc32.h"

#include <array>

namespace rhap::io {
namespace {

// table[b] = the register after shifting byte b through the reflected polynomial eight times.
constexpr std::array<uint32_t, 256> make_table() {
  std::array<uint32_t, 256> table{};
  for (uint32_t b = 0; b < 256; ++b) {
    uint32_t r = b;
    for (int bit = 0; bit < 8; ++bit) r = (r & 1u) ? (r >> 1) ^ 0xEDB88320u : r >> 1;
    table[b] = r;
  }
  return table;
}
constexpr std::array<uint32_t, 256> kTable = make_table();

}  // namespace

void Crc32::update(const void* data, size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  uint32_t r = state_;
  for (size_t i = 0; i < size; ++i) r = kTable[(r ^ p[i]) & 0xFFu] ^ (r >> 8);
  state_ = r;
}

uint32_t crc32(std::string_view bytes) {
  Crc32 c;
  c.update(bytes);
  return c.value();
}

}  // namespace rhap::io

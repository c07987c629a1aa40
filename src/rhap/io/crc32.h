#pragma once
// CRC-32 as zlib, PNG and MCAP use it (IEEE 802.3): reflected polynomial 0xEDB88320, initial value
// 0xFFFFFFFF, final XOR 0xFFFFFFFF; crc32("123456789") = 0xCBF43926.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace rhap::io {

// A running CRC-32: update() with consecutive pieces gives the CRC of their concatenation.
class Crc32 {
 public:
  void update(const void* data, size_t size);
  void update(std::string_view bytes) { update(bytes.data(), bytes.size()); }
  uint32_t value() const { return state_ ^ 0xFFFFFFFFu; }

 private:
  uint32_t state_ = 0xFFFFFFFFu;
};

uint32_t crc32(std::string_view bytes);

}  // namespace rhap::io

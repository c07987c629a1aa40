// Map images (io/ros_map.h read_gray_image: PGM P5/P2 by rhap, PNG by libpng). The first byte
// picks the reader (even: .pgm, odd: .png); the rest is the file.
#include "fuzz_support.h"
#include "rhap/io/ros_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const bool png = data[0] & 1;
  const std::string path =
      rhap::fuzz::write_file(png ? "i.png" : "i.pgm", rhap::fuzz::text(data + 1, size - 1));
  RHAP_FUZZ_EXPECT_ERRORS({
    const rhap::io::GrayImage im = rhap::io::read_gray_image(path);
    if (static_cast<int64_t>(im.samples.size()) != im.width * im.height) __builtin_trap();
  });
  return 0;
}

// Obstacle image + homography (io/prediction_map.h, the ETH/UCY maps): the input is the 3x3
// homography text, a break, then the image (written as m.pgm, or m.png when it starts with the
// PNG signature byte 0x89).
#include "fuzz_support.h"
#include "rhap/io/prediction_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = rhap::fuzz::split(data, size, 2);
  const std::string h = rhap::fuzz::write_file("H.txt", parts[0]);
  const bool png = !parts[1].empty() && static_cast<unsigned char>(parts[1][0]) == 0x89;
  const std::string image = rhap::fuzz::write_file(png ? "m.png" : "m.pgm", parts[1]);
  RHAP_FUZZ_EXPECT_ERRORS({
    rhap::io::ImageMapOptions options;
    options.max_cells = 1 << 20;  // a 1 M-cell grid already costs an EDT per input
    (void)rhap::io::load_prediction_map(image, h, options);
  });
  return 0;
}

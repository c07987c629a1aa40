// Point-obstacle files (io/datasets.h read_point_obstacles).
#include "fuzz_support.h"
#include "rhap/io/datasets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rhap::fuzz::write_file("obstacles.txt", rhap::fuzz::text(data, size));
  RHAP_FUZZ_EXPECT_ERRORS((void)rhap::io::read_point_obstacles(path));
  return 0;
}

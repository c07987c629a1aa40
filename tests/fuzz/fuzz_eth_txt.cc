// ETH/UCY text tracks (io/datasets.h read_eth_txt).
#include "fuzz_support.h"
#include "rhap/io/datasets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rhap::fuzz::write_file("a.txt", rhap::fuzz::text(data, size));
  RHAP_FUZZ_EXPECT_ERRORS((void)rhap::io::read_eth_txt(path, 0.4));
  return 0;
}

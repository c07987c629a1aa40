// .npy reader (io/npy.h): read_npy, then the values as the grid readers take them.
#include "fuzz_support.h"
#include "rhap/io/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rhap::fuzz::write_file("a.npy", rhap::fuzz::text(data, size));
  RHAP_FUZZ_EXPECT_ERRORS({
    const rhap::io::NpyArray a = rhap::io::read_npy(path);
    if (a.dtype == "float64") (void)rhap::io::npy_values<double>(a, path);
    if (a.dtype == "float32") (void)rhap::io::npy_values<float>(a, path);
    if (a.dtype == "uint8") (void)rhap::io::npy_values<uint8_t>(a, path);
    if (a.dtype == "int32") (void)rhap::io::npy_values<int32_t>(a, path);
  });
  return 0;
}

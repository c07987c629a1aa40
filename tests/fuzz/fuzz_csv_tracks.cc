// rhap CSV tracks (io/datasets.h read_csv_tracks).
#include "fuzz_support.h"
#include "rhap/io/datasets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rhap::fuzz::write_file("a.csv", rhap::fuzz::text(data, size));
  RHAP_FUZZ_EXPECT_ERRORS((void)rhap::io::read_csv_tracks(path));
  return 0;
}

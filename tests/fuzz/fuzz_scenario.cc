// Scenario YAML (io/scenario.h): the input is the scenario, a break, then the scene it may name
// as `scene: scene.yaml`.
#include "fuzz_support.h"
#include "rhap/io/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = rhap::fuzz::split(data, size, 2);
  const std::string path = rhap::fuzz::write_file("scenario.yaml", parts[0]);
  rhap::fuzz::write_file("scene.yaml", parts[1]);
  RHAP_FUZZ_EXPECT_ERRORS((void)rhap::io::read_scenario(path));
  return 0;
}

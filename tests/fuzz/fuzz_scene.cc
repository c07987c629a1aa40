// Scene YAML (io/scene.h): read_scene, then rasterised as `rhap plan` does (2-D and 3-D). A
// `ros_map:` entry may name map.yaml, which is the second part of the input (its image the third,
// as m.pgm).
#include "fuzz_support.h"
#include "rhap/io/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = rhap::fuzz::split(data, size, 3);
  const std::string path = rhap::fuzz::write_file("scene.yaml", parts[0]);
  rhap::fuzz::write_file("map.yaml", parts[1]);
  rhap::fuzz::write_file("m.pgm", parts[2]);
  RHAP_FUZZ_EXPECT_ERRORS({
    const rhap::io::Scene scene = rhap::io::read_scene(path);
    if (scene.dimensions == 2)
      (void)rhap::io::rasterise2(scene);
    else
      (void)rhap::io::rasterise3(scene);
  });
  return 0;
}

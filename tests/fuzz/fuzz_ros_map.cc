// ROS map_server map (io/ros_map.h): the input is the YAML, a break, then the image bytes, written
// as both m.pgm and m.png beside it (seeds name one of them in `image:`).
#include "fuzz_support.h"
#include "rhap/io/ros_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = rhap::fuzz::split(data, size, 2);
  const std::string yaml = rhap::fuzz::write_file("map.yaml", parts[0]);
  rhap::fuzz::write_file("m.pgm", parts[1]);
  rhap::fuzz::write_file("m.png", parts[1]);
  RHAP_FUZZ_EXPECT_ERRORS({
    rhap::io::RosMapOptions options;
    options.unknown_is_occupied = !parts[1].empty() && (parts[1].back() & 1);
    (void)rhap::io::read_ros_map(yaml, options);
  });
  return 0;
}

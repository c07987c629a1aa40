// Writes the MCAP files tests/mcap/foxglove_mcap.sh reads back with @mcap/core: a recorded run
// of change_of_places (cvm, seed 0) with head-camera images, zstd chunks of 256 KiB, as
// OUT_DIR/sim.mcap; two shortened runs without compression as OUT_DIR/multi-*.mcap.
// Usage: rhap_mcap_sample OUT_DIR SCENARIO.yaml
#include <iostream>
#include <nlohmann/json.hpp>

#include "rhap/core/error.h"
#include "rhap/io/scenario.h"
#include "rhap/sim/episode_mcap.h"

int main(int argc, char** argv) {
  using namespace rhap;
  if (argc != 3) {
    std::cerr << "usage: rhap_mcap_sample OUT_DIR SCENARIO.yaml\n";
    return 2;
  }
  try {
    const std::string out = argv[1];
    const io::Scenario sc = io::read_scenario(argv[2]);
    sim::EpisodeParams ep;
    ep.record = true;
    const sim::EpisodeResult run = sim::run_episode(sc, pipeline::PredictionMode::kCvm, 0, ep);
    sim::SimMcapParams p;
    p.camera_images = true;
    p.camera_period_s = 2.0;
    p.camera_scale = 0.25;
    p.mcap.chunk_size_bytes = 256 * 1024;
    const nlohmann::json summary = {{"scenario", sc.name}, {"runs", 1}};
    for (const std::string& f : sim::write_sim_mcap(out + "/sim.mcap", {sc}, {run}, summary, p))
      std::cout << f << "\n";
    sim::EpisodeResult a = run, b = run;
    a.frames.resize(std::min<size_t>(a.frames.size(), 20));
    b.frames.resize(std::min<size_t>(b.frames.size(), 10));
    b.method = "none";
    sim::SimMcapParams plain;
    plain.mcap.compression = "";
    plain.mcap.chunk_size_bytes = 64 * 1024;
    for (const std::string& f :
         sim::write_sim_mcap(out + "/multi.mcap", {sc}, {a, b}, nullptr, plain))
      std::cout << f << "\n";
  } catch (const Error& e) {
    std::cerr << "rhap_mcap_sample: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

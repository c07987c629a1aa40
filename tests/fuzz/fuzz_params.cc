// Parameter and config YAML readers: io/params_yaml.h (`--config FILE`: every section `rhap`
// reads, each applied onto its params struct as the CLI does) and the ATLAS dataset config
// (io/datasets.h read_atlas_dataset_config). Both read the same input.
#include "fuzz_support.h"
#include "rhap/distance/predicted_people.h"
#include "rhap/io/datasets.h"
#include "rhap/io/params_yaml.h"
#include "rhap/planning/planner.h"
#include "rhap/prediction/gp_predictor.h"
#include "rhap/prediction/tracks.h"

namespace {

template <class P>
void apply(const std::vector<std::pair<std::string, rhap::ParamTree>>& sections,
           const std::string& name) {
  P p;
  rhap::from_tree(rhap::io::params_section(sections, name), &p, "config.yaml: " + name);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rhap::fuzz::write_file("config.yaml", rhap::fuzz::text(data, size));
  RHAP_FUZZ_EXPECT_ERRORS({
    const auto sections =
        rhap::io::read_params_yaml(path, {"planner", "receding_horizon", "predictor", "composite",
                                          "tracks", "walkers", "perception", "static_map"});
    apply<rhap::planning::PlannerParams>(sections, "planner");
    apply<rhap::prediction::GpPredictorParams>(sections, "predictor");
    apply<rhap::distance::CompositeParams>(sections, "composite");
    apply<rhap::prediction::TrackParams>(sections, "tracks");
  });
  RHAP_FUZZ_EXPECT_ERRORS({
    const rhap::io::AtlasDatasetConfig c = rhap::io::read_atlas_dataset_config(path);
    (void)rhap::io::atlas_protocol(c);
  });
  return 0;
}

#include "rhap/prediction/evaluate.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "rhap/core/error.h"
#include "rhap/io/datasets.h"
#include "rhap/prediction/baselines.h"
#include "support/data_dir.h"

namespace rhap::prediction {
namespace {

// People walking straight (or wiggling) lines that enter and leave at different times.
Dataset synthetic(bool wiggle) {
  Dataset d;
  d.name = wiggle ? "wiggle" : "straight";
  for (int id = 0; id < 12; ++id) {
    TrackRecord t;
    t.id = id;
    // Two waves: ids 0, 2, … walk steps 0 … ≥ 39, odd ids steps 30 … ≥ 89.
    const int first = 30 * (id % 2), n = (id % 2 ? 60 : 40) + 4 * (id % 3);
    for (int k = first; k < first + n; ++k) {
      const double s = 0.4 * k;
      const double w = wiggle ? 0.3 * std::sin(1.7 * k + id) : 0.0;
      t.times_s.push_back(s);
      t.positions_m.emplace_back(0.5 * id + (0.8 + 0.05 * id) * s, -1.0 + 0.3 * s + w);
    }
    d.tracks.push_back(t);
  }
  return d;
}

TEST(Evaluate, ConstantVelocityIsExactAndCountsAgree) {
  const CvmPredictor cvm;
  const LvmPredictor lvm;
  ProtocolParams p = ProtocolParams::atlas();
  const EvaluationTable t = evaluate(synthetic(false), p, {&cvm, &lvm});
  ASSERT_EQ(t.methods.size(), 2u);
  EXPECT_EQ(t.methods[0].method, "CVM");
  EXPECT_EQ(t.protocol, p.describe());
  const size_t n = extract_problems(synthetic(false), p).size();
  ASSERT_GT(n, 0u);
  for (const MethodResult& m : t.methods) {
    ASSERT_EQ(m.cells.size(), 4u);
    EXPECT_EQ(m.cells[3].horizon_steps, 20);
    for (const EvaluationCell& c : m.cells) {
      EXPECT_EQ(c.problems(), static_cast<int64_t>(n));
      EXPECT_NEAR(c.ade_m.mean(), 0.0, 1e-9);
      EXPECT_NEAR(c.fde_m.mean(), 0.0, 1e-9);
      EXPECT_GE(c.agent_ade_m.count, c.problems());
    }
  }
}

TEST(Evaluate, ShardsMergeToTheUnshardedTable) {
  const CvmPredictor cvm;
  const LvmPredictor lvm;
  const Dataset d = synthetic(true);
  const ProtocolParams p = ProtocolParams::atlas();
  for (bool per_horizon : {false, true}) {
    EvaluationParams e;
    e.windows_per_horizon = per_horizon;
    const EvaluationTable whole = evaluate(d, p, {&cvm, &lvm}, e);
    std::vector<EvaluationTable> shards;
    for (int k = 0; k < 3; ++k) {
      EvaluationParams s = e;
      s.shard_index = k;
      s.shard_count = 3;
      // Through JSON, as shards computed elsewhere would arrive.
      const nlohmann::json j = evaluate(d, p, {&cvm, &lvm}, s);
      shards.push_back(j.get<EvaluationTable>());
    }
    std::swap(shards[0], shards[2]);  // order does not matter
    const EvaluationTable merged = merge_shards(shards);
    EXPECT_EQ(merged.shard_count, 1);
    for (size_t m = 0; m < 2; ++m) {
      for (size_t c = 0; c < 4; ++c) {
        const EvaluationCell& a = whole.methods[m].cells[c];
        const EvaluationCell& b = merged.methods[m].cells[c];
        EXPECT_EQ(a.ade_m.count, b.ade_m.count);
        EXPECT_EQ(a.agent_fde_m.count, b.agent_fde_m.count);
        EXPECT_NEAR(a.ade_m.mean(), b.ade_m.mean(), 1e-12);
        EXPECT_NEAR(a.fde_m.std(), b.fde_m.std(), 1e-9);
        EXPECT_NEAR(a.per_track_mean().ade_m, b.per_track_mean().ade_m, 1e-12);
        EXPECT_EQ(a.tracks.size(), b.tracks.size());
        EXPECT_GT(a.ade_m.mean(), 0.0);
      }
    }
    if (per_horizon) {  // shorter horizons then have at least as many problems
      EXPECT_GE(whole.methods[0].cells[0].problems(), whole.methods[0].cells[3].problems());
    }
  }
  std::vector<EvaluationTable> missing(2);
  missing[0].shard_count = missing[1].shard_count = 3;
  EXPECT_THROW(merge_shards(missing), Error);
}

TEST(Evaluate, BadInput) {
  const CvmPredictor cvm;
  EvaluationParams e;
  e.horizons_s = {1.0};  // not a multiple of 0.4 s
  EXPECT_THROW(evaluate(synthetic(false), ProtocolParams::atlas(), {&cvm}, e), Error);
  EXPECT_THROW(evaluate(synthetic(false), ProtocolParams::atlas(), {}), Error);
  e = {};
  e.shard_index = 2;
  e.shard_count = 2;
  EXPECT_THROW(evaluate(synthetic(false), ProtocolParams::atlas(), {&cvm}, e), Error);

  struct Broken : Predictor {
    std::string name() const override { return "broken"; }
    Prediction predict(const PredictionScene& s, int h) const override {
      return Prediction(s.people.size(), std::vector<Vec2>(h, Vec2(std::nan(""), 0.0)));
    }
  } broken;
  try {
    evaluate(synthetic(false), ProtocolParams::atlas(), {&broken});
    FAIL() << "expected an error";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("method broken, problem 0"), std::string::npos)
        << err.what();
  }
}

// The README's protocol on ETH and Hotel (ATLAS ndjson copies) for the paper's CVM and LVM. The
// completeness rules leave few windows; the counts were cross-checked with an independent
// re-implementation of ATLAS's extraction (frame-based, outside this repository).
TEST(Evaluate, EthHotelCvmLvm) {
  const std::string data = test::repo_data_dir();
  const std::string dir = test::external_data_dir() + "/eth_ucy/atlas_ndjson";
  SKIP_WITHOUT_EXTERNAL_DATA("ETH/UCY (ETH and Hotel in ATLAS ndjson)", dir + "/biwi_eth.ndjson");
  const CvmPredictor cvm;
  const LvmPredictor lvm;
  const AtlasCvmPredictor atlas_cvm;
  struct Case {
    const char* name;
    std::vector<int64_t> per_horizon;  // problems at 1.6/3.2/4.8/8.0 s, windows per horizon
    int64_t longest;                   // problems when every window must reach 8.0 s
  };
  for (const Case& c : {Case{"eth", {88, 50, 24, 7}, 7}, Case{"hotel", {10, 4, 0, 0}, 0}}) {
    const io::AtlasDatasetConfig cfg =
        io::read_atlas_dataset_config(data + "/atlas_cfg/dataset_config_" + c.name + ".yaml");
    const Dataset d = io::read_atlas_ndjson(dir + "/biwi_" + std::string(c.name) + ".ndjson",
                                            cfg.frame_period_s());
    for (const ProtocolParams& p : {ProtocolParams::atlas(), ProtocolParams::atlas_causal()}) {
      for (bool per_horizon : {false, true}) {
        EvaluationParams e;
        e.windows_per_horizon = per_horizon;
        const EvaluationTable t = evaluate(d, p, {&cvm, &lvm, &atlas_cvm}, e);
        std::printf("%s\n", format_table(t).c_str());
        for (const MethodResult& m : t.methods) {
          for (size_t h = 0; h < 4; ++h) {
            const EvaluationCell& cell = m.cells[h];
            EXPECT_EQ(cell.problems(), per_horizon ? c.per_horizon[h] : c.longest)
                << c.name << " " << m.method << " " << cell.horizon_s;
            if (cell.problems() == 0) continue;
            EXPECT_GT(cell.ade_m.mean(), 0.01) << c.name;
            EXPECT_LT(cell.ade_m.mean(), 2.0) << c.name;
            EXPECT_GE(cell.fde_m.mean(), cell.ade_m.mean()) << c.name;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace rhap::prediction

#pragma once
// The predictor registry: every predictor by the name rhap's tables use. Adding a predictor is
// its class plus one line in registry.cc.
//   cvm, lvm, atlas-cvm            constant velocity (last step / mean step / ATLAS's variant)
//   sof, zan, kara                 social forces (ATLAS's parameter sets)
//   rhap                           the GP predictor with PredictorChoice::rhap
//   rhap-no-intent | -no-robot | -no-map | -no-blend | -no-trend   its ablations
//   rhap-paper                     the paper's method as published (GpPredictorParams::paper_thor)
#include <memory>
#include <string>
#include <vector>

#include "rhap/prediction/gp_predictor.h"
#include "rhap/prediction/scene.h"

namespace rhap::prediction {

struct PredictorChoice {
  GpPredictorParams rhap;                // the base of rhap and its ablations
  std::string social_force = "default";  // sof / zan / kara parameters: default, thor1, thor3
};

// The predictor `name`, reporting `name` as its name(). Throws rhap::Error for an unknown name or
// social-force set (listing the allowed ones) and for invalid rhap parameters.
std::unique_ptr<Predictor> make_predictor(const std::string& name,
                                          const PredictorChoice& choice = {});

// Every name make_predictor accepts, in the order the tables list them.
std::vector<std::string> predictor_names();

// The GP predictor's presets: "default" (the shipped defaults), "thor" (the paper's method, Qc
// 0.05) and "oxford-ihm" (Qc 0.2). Throws rhap::Error for an unknown name.
GpPredictorParams gp_predictor_preset(const std::string& name);

}  // namespace rhap::prediction

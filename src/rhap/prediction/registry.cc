#include "rhap/prediction/registry.h"

#include "rhap/core/error.h"
#include "rhap/prediction/baselines.h"
#include "rhap/prediction/social_force.h"

namespace rhap::prediction {
namespace {

// A predictor under the name it was asked for (the tables' method column).
class Named final : public Predictor {
 public:
  Named(std::string name, std::unique_ptr<Predictor> inner)
      : name_(std::move(name)), inner_(std::move(inner)) {}
  std::string name() const override { return name_; }
  Prediction predict(const PredictionScene& scene, int horizon_steps) const override {
    return inner_->predict(scene, horizon_steps);
  }
  Forecast forecast(const PredictionScene& scene, int horizon_steps) const override {
    return inner_->forecast(scene, horizon_steps);
  }

 private:
  std::string name_;
  std::unique_ptr<Predictor> inner_;
};

template <class Params>
Params social_force_params(const std::string& set) {
  if (set == "thor1") return Params::thor_tuned();
  if (set == "thor3") return Params::thor3_tuned();
  return Params::atlas_default();
}

}  // namespace

std::vector<std::string> predictor_names() {
  return {"cvm",           "lvm",           "atlas-cvm",      "sof",           "zan",
          "kara",          "rhap",          "rhap-no-intent", "rhap-no-robot", "rhap-no-map",
          "rhap-no-blend", "rhap-no-trend", "rhap-paper"};
}

GpPredictorParams gp_predictor_preset(const std::string& name) {
  if (name == "default") return GpPredictorParams{};
  if (name == "thor") return GpPredictorParams::paper_thor();
  if (name == "oxford-ihm") return GpPredictorParams::paper_oxford_ihm();
  throw Error("--preset: unknown '" + name +
              "'; use default, thor (the paper's method, Qc 0.05) or oxford-ihm (Qc 0.2)");
}

std::unique_ptr<Predictor> make_predictor(const std::string& m, const PredictorChoice& choice) {
  const std::string& sp = choice.social_force;
  check(sp == "default" || sp == "thor1" || sp == "thor3", "--sf-params",
        "'" + sp + "' is not one of default, thor1, thor3");
  std::unique_ptr<Predictor> p;
  if (m == "cvm") {
    p = std::make_unique<CvmPredictor>(SingleSample::kStationary);
  } else if (m == "lvm") {
    p = std::make_unique<LvmPredictor>(SingleSample::kStationary);
  } else if (m == "atlas-cvm") {
    p = std::make_unique<AtlasCvmPredictor>(AtlasCvmParams{}, SingleSample::kStationary);
  } else if (m == "sof") {
    p = std::make_unique<SofPredictor>(social_force_params<SofParams>(sp));
  } else if (m == "zan") {
    p = std::make_unique<ZanPredictor>(social_force_params<ZanParams>(sp));
  } else if (m == "kara") {
    p = std::make_unique<KaraPredictor>(social_force_params<KaraParams>(sp));
  } else if (m == "rhap" || m == "rhap-no-intent" || m == "rhap-no-robot" || m == "rhap-no-map" ||
             m == "rhap-no-blend" || m == "rhap-no-trend" || m == "rhap-paper") {
    GpPredictorParams g = m == "rhap-paper" ? GpPredictorParams::paper_thor() : choice.rhap;
    g.use_goals = m != "rhap-no-intent";
    g.use_robot = m != "rhap-no-robot";
    g.use_map = m != "rhap-no-map";
    if (m == "rhap-no-blend") g.blend = false;
    if (m == "rhap-no-trend") g.speed_trend.tau_s = g.turn_trend.tau_s = 0.0;
    p = std::make_unique<GpPredictor>(g);
  } else {
    throw Error("--methods: unknown method '" + m +
                "'; use cvm, lvm, atlas-cvm, sof, zan, kara, rhap, rhap-no-intent, "
                "rhap-no-robot, rhap-no-map, rhap-no-blend, rhap-no-trend, rhap-paper");
  }
  return std::make_unique<Named>(m, std::move(p));
}

}  // namespace rhap::prediction

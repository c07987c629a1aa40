#pragma once
// Whether the dnn back-end's model files are installed (`make models`), and a skip for tests
// that need them: they never pass silently without the models.
#include <gtest/gtest.h>

#include <filesystem>

#include "rhap/perception/dnn_segmenter.h"

namespace rhap::test {

inline bool dnn_models_present() {
  const std::string dir = perception::default_model_dir();
  return std::filesystem::exists(perception::dnn_detector_model_path(dir)) &&
         std::filesystem::exists(perception::dnn_selfie_model_path(dir));
}

}  // namespace rhap::test

#define SKIP_WITHOUT_DNN_MODELS(what)                                                   \
  if (!::rhap::test::dnn_models_present())                                              \
  GTEST_SKIP() << "dnn models not found in " << ::rhap::perception::default_model_dir() \
               << " (run `make models`, or set RHAP_MODEL_DIR); " << (what)

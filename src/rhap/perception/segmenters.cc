// make_segmenter: the back-end registry of segmenter.h.
#include "rhap/core/error.h"
#include "rhap/perception/dnn_segmenter.h"
#include "rhap/perception/hog_segmenter.h"
#include "rhap/perception/segmenter.h"
#include "rhap/perception/truth_segmenter.h"

namespace rhap::perception {

std::unique_ptr<Segmenter> make_segmenter(const std::string& name,
                                          const SegmenterOptions& options) {
  if (name == "truth") return std::make_unique<TruthSegmenter>();
  if (name == "dnn") return make_dnn_segmenter(options);
  if (name == "hog") return make_hog_segmenter();
  throw Error("segmentation back-end '" + name + "' is unknown; allowed: truth, dnn, hog");
}

}  // namespace rhap::perception

#include "rhap/perception/truth_segmenter.h"

#include <algorithm>
#include <array>
#include <map>

#include "rhap/core/error.h"

namespace rhap::perception {

std::vector<PersonMask> TruthSegmenter::segment(const RgbdFrame& frame) {
  validate(frame);
  check(!frame.truth_instances.empty(), "truth back-end",
        "the frame at t = " + format_number(frame.stamp_s()) +
            " s has no truth instance labels (only rendered frames do); use --backend dnn or hog "
            "for real images");
  const int W = frame.intrinsics.width, H = frame.intrinsics.height;
  std::map<int, size_t> index;  // label → position in out
  std::vector<PersonMask> out;
  std::vector<std::array<int, 4>> bounds;  // u_min, v_min, u_max, v_max
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const int label = frame.truth_instances.at(u, v);
      if (label == 0) continue;
      auto [it, inserted] = index.try_emplace(label, out.size());
      if (inserted) {
        PersonMask m;
        m.mask = MaskImage(W, H, 0);
        m.score = 1.0;
        m.truth_id = label - 1;
        out.push_back(std::move(m));
        bounds.push_back({u, v, u, v});
      }
      out[it->second].mask.at(u, v) = 255;
      auto& b = bounds[it->second];
      b[0] = std::min(b[0], u), b[1] = std::min(b[1], v);
      b[2] = std::max(b[2], u), b[3] = std::max(b[3], v);
    }
  for (size_t i = 0; i < out.size(); ++i)
    out[i].box = {bounds[i][0], bounds[i][1], bounds[i][2] - bounds[i][0] + 1,
                  bounds[i][3] - bounds[i][1] + 1};
  return out;
}

}  // namespace rhap::perception

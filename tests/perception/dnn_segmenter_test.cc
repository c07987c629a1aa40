// The dnn back-end: CenterNet decoding and NMS against slow oracles on seeded synthetic heat maps,
// depth gating of overlapping people, model-file errors, and — when `make models` has run and
// Debian's darknet package provides its sample photo — detection on a real photograph.
#include "rhap/perception/dnn_segmenter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/perception/depth_gate.h"
#include "support/dnn_models.h"
#include "support/error_text.h"
#include "support/image_file.h"

namespace rhap::perception {
namespace {

namespace fs = std::filesystem;

const char* const kPersonPhoto = "/usr/share/darknet/data/person.jpg";  // Debian package darknet

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "rhap_dnn_segmenter_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// ------------------------------------------------------------------ decoding: slow oracle
struct Maps {
  int classes, height, width;
  std::vector<float> heat, offsets;
};

// Gaussian blobs per class on low noise, with integer-quantised values so that plateaus (ties)
// occur; offsets uniform in [0, 40).
Maps random_maps(uint32_t seed, int classes, int height, int width) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Maps m{classes, height, width, {}, {}};
  m.heat.assign(static_cast<size_t>(classes) * height * width, 0.0f);
  m.offsets.resize(static_cast<size_t>(4) * height * width);
  for (float& o : m.offsets) o = static_cast<float>(40.0 * unit(rng));
  for (int c = 0; c < classes; ++c) {
    const int blobs = 1 + static_cast<int>(unit(rng) * 6);
    std::vector<double> bx(blobs), by(blobs), bs(blobs), ba(blobs);
    for (int k = 0; k < blobs; ++k) {
      bx[k] = unit(rng) * width, by[k] = unit(rng) * height;
      bs[k] = 0.7 + 2.0 * unit(rng), ba[k] = 0.2 + 0.8 * unit(rng);
    }
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        double v = 0.05 * unit(rng);
        for (int k = 0; k < blobs; ++k) {
          const double d2 = (x - bx[k]) * (x - bx[k]) + (y - by[k]) * (y - by[k]);
          v = std::max(v, ba[k] * std::exp(-d2 / (2 * bs[k] * bs[k])));
        }
        m.heat[(static_cast<size_t>(c) * height + y) * width + x] =
            static_cast<float>(std::round(v * 50.0) / 50.0);
      }
    }
  }
  return m;
}

// The graph's own definition: peaks = cells equal to their 3 × 3 max-pool (SAME padding), score
// ≥ threshold; all of them, sorted by score then by cell index (the stable order).
std::vector<ScoredBox> oracle_decode(const Maps& m, int cls, double thr, double stride) {
  const int H = m.height, W = m.width;
  auto heat = [&](int y, int x) { return m.heat[(static_cast<size_t>(cls) * H + y) * W + x]; };
  std::vector<float> pooled(static_cast<size_t>(H) * W, -std::numeric_limits<float>::infinity());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int yy = std::max(0, y - 1); yy <= std::min(H - 1, y + 1); ++yy)
        for (int xx = std::max(0, x - 1); xx <= std::min(W - 1, x + 1); ++xx)
          pooled[y * W + x] = std::max(pooled[y * W + x], heat(yy, xx));
  std::vector<std::pair<int, ScoredBox>> found;
  const size_t plane = static_cast<size_t>(H) * W;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      if (heat(y, x) != pooled[y * W + x] || heat(y, x) < thr) continue;
      const size_t i = static_cast<size_t>(y) * W + x;
      ScoredBox b{stride * x - m.offsets[i],
                  stride * y - m.offsets[plane + i],
                  stride * x + m.offsets[2 * plane + i],
                  stride * y + m.offsets[3 * plane + i],
                  heat(y, x),
                  cls};
      found.push_back({static_cast<int>(i), b});
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.second.score != b.second.score ? a.second.score > b.second.score : a.first < b.first;
  });
  std::vector<ScoredBox> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

void expect_same_boxes(const std::vector<ScoredBox>& got, const std::vector<ScoredBox>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_FLOAT_EQ(got[i].score, want[i].score) << i;
    EXPECT_FLOAT_EQ(got[i].x0, want[i].x0) << i;
    EXPECT_FLOAT_EQ(got[i].y0, want[i].y0) << i;
    EXPECT_FLOAT_EQ(got[i].x1, want[i].x1) << i;
    EXPECT_FLOAT_EQ(got[i].y1, want[i].y1) << i;
    EXPECT_EQ(got[i].class_id, want[i].class_id) << i;
  }
}

TEST(DnnDecode, MatchesTheMaxPoolOracleOnSeededRandomHeatMaps) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const Maps m = random_maps(seed, 3, 24 + seed % 5, 31 - seed % 4);
    for (int cls = 0; cls < 3; ++cls) {
      for (double thr : {0.0, 0.1, 0.3, 0.6}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + " class " + std::to_string(cls) +
                     " threshold " + std::to_string(thr));
        const auto got = decode_centernet(m.heat.data(), m.offsets.data(), m.classes, m.height,
                                          m.width, cls, thr, 4.0, 100000);
        expect_same_boxes(got, oracle_decode(m, cls, thr, 4.0));
      }
    }
  }
}

TEST(DnnDecode, BoxIsTheCellCentreTimesStrideMinusAndPlusTheOffsets) {
  const int H = 16, W = 16;
  std::vector<float> heat(2 * H * W, 0.0f), off(4 * H * W, 0.0f);
  const int y = 5, x = 10;
  heat[1 * H * W + y * W + x] = 0.9f;  // class 1
  heat[0 * H * W + 2 * W + 3] = 0.8f;  // class 0 elsewhere: not decoded for class 1
  const float l = 3, t = 5, r = 7, b = 11;
  off[0 * H * W + y * W + x] = l, off[1 * H * W + y * W + x] = t;
  off[2 * H * W + y * W + x] = r, off[3 * H * W + y * W + x] = b;
  const auto got = decode_centernet(heat.data(), off.data(), 2, H, W, 1, 0.5, 4.0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_DOUBLE_EQ(got[0].x0, 4.0 * x - l);
  EXPECT_DOUBLE_EQ(got[0].y0, 4.0 * y - t);
  EXPECT_DOUBLE_EQ(got[0].x1, 4.0 * x + r);
  EXPECT_DOUBLE_EQ(got[0].y1, 4.0 * y + b);
  EXPECT_FLOAT_EQ(got[0].score, 0.9f);
  EXPECT_EQ(got[0].class_id, 1);
  EXPECT_ERROR_HAS(decode_centernet(heat.data(), off.data(), 2, H, W, 2, 0.5), "class_id = 2");
}

TEST(DnnDecode, ThresholdIsInclusiveAndMaxPeaksKeepsTheBest) {
  const int H = 8, W = 24;
  std::vector<float> heat(H * W, 0.0f), off(4 * H * W, 1.0f);
  const float scores[] = {0.5f, 0.7f, 0.49f, 0.9f, 0.6f};
  for (int k = 0; k < 5; ++k) heat[4 * W + 2 + 4 * k] = scores[k];  // isolated peaks
  auto count = [&](double thr, int max_peaks) {
    return decode_centernet(heat.data(), off.data(), 1, H, W, 0, thr, 4.0, max_peaks);
  };
  EXPECT_EQ(count(0.5, 100).size(), 4u);  // 0.5 itself is kept, 0.49 is not
  EXPECT_EQ(count(0.5000001, 100).size(), 3u);
  EXPECT_EQ(count(0.95, 100).size(), 0u);
  const auto best2 = count(0.0, 2);
  ASSERT_EQ(best2.size(), 2u);
  EXPECT_FLOAT_EQ(best2[0].score, 0.9f);
  EXPECT_FLOAT_EQ(best2[1].score, 0.7f);
}

TEST(DnnDecode, APlateauOfEqualScoresGivesOnePeakPerCellLikeTheGraph) {
  const int H = 6, W = 6;
  std::vector<float> heat(H * W, 0.1f), off(4 * H * W, 0.0f);
  heat[2 * W + 2] = heat[2 * W + 3] = 0.8f;  // two equal neighbours: both equal their max-pool
  EXPECT_EQ(decode_centernet(heat.data(), off.data(), 1, H, W, 0, 0.5).size(), 2u);
}

// ------------------------------------------------------------------ NMS: slow oracle
// IoU by counting unit cells of integer boxes.
double oracle_iou(const ScoredBox& a, const ScoredBox& b) {
  int inter = 0, uni = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool ia = x >= a.x0 && x < a.x1 && y >= a.y0 && y < a.y1;
      const bool ib = x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
      inter += ia && ib;
      uni += ia || ib;
    }
  }
  return uni ? static_cast<double>(inter) / uni : 0.0;
}

TEST(DnnNms, IouMatchesCellCountingOnRandomIntegerBoxes) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pos(0, 50), size(1, 13);
  for (int trial = 0; trial < 300; ++trial) {
    const int ax = pos(rng), ay = pos(rng), bx = pos(rng) / 4 + ax / 2, by = pos(rng) / 4 + ay / 2;
    const ScoredBox a{double(ax), double(ay), double(ax + size(rng)), double(ay + size(rng)), 1, 0};
    const ScoredBox b{double(bx), double(by), double(bx + size(rng)), double(by + size(rng)), 1, 0};
    EXPECT_NEAR(intersection_over_union(a, b), oracle_iou(a, b), 1e-12);
  }
}

TEST(DnnNms, MatchesTheSuppressionFlagOracleOnSeededRandomBoxes) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pos(0, 40), size(4, 20), score(0, 20);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<ScoredBox> boxes;
    const int n = 1 + trial % 25;
    for (int i = 0; i < n; ++i) {
      const int x = pos(rng), y = pos(rng);
      boxes.push_back({double(x), double(y), double(x + size(rng)), double(y + size(rng)),
                       score(rng) / 20.0, 0});
    }
    const double thr = (trial % 5) * 0.2;
    // Oracle: order by score (ties by input order); walk it, and each box not yet suppressed is
    // kept and suppresses every later box overlapping it by more than thr.
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return boxes[a].score > boxes[b].score; });
    std::vector<bool> suppressed(n, false);
    std::vector<ScoredBox> want;
    for (int i = 0; i < n; ++i) {
      if (suppressed[order[i]]) continue;
      want.push_back(boxes[order[i]]);
      for (int j = i + 1; j < n; ++j)
        if (oracle_iou(boxes[order[i]], boxes[order[j]]) > thr) suppressed[order[j]] = true;
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_same_boxes(non_max_suppression(boxes, thr), want);
  }
}

TEST(DnnNms, IdenticalBoxesCollapseDisjointBoxesStay) {
  const ScoredBox a{0, 0, 10, 10, 0.9, 0}, b{0, 0, 10, 10, 0.8, 0}, c{20, 0, 30, 10, 0.7, 0};
  const auto kept = non_max_suppression({b, c, a}, 0.5);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_DOUBLE_EQ(kept[0].score, 0.9);
  EXPECT_DOUBLE_EQ(kept[1].score, 0.7);
  EXPECT_EQ(non_max_suppression({a, b}, 1.0).size(), 2u);  // IoU 1 is not "more than" 1
}

// ------------------------------------------------------------------ depth gating
// Two people seen from the front, overlapping in the image: A at 2 m in front (columns
// [200, 300)), B at 4 m behind (columns [260, 380)), rows [100, 450); a wall at 8 m; a few
// pixels without a return on each person.
struct TwoPeople {
  DepthImage depth{640, 480, 8.0f};
  PixelBox box_a{190, 90, 120, 370}, box_b{250, 70, 140, 390};
  bool in_a(int u, int v) const { return u >= 200 && u < 300 && v >= 100 && v < 450; }
  bool in_b(int u, int v) const {
    return !in_a(u, v) && u >= 260 && u < 380 && v >= 100 && v < 450;
  }
  TwoPeople() {
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        if (in_a(u, v)) depth.at(u, v) = 2.0f + 0.1f * ((u + v) % 3);  // a body is not flat
        if (in_b(u, v)) depth.at(u, v) = 4.0f - 0.1f * (u % 2);
      }
    }
    depth.at(250, 300) = std::numeric_limits<float>::quiet_NaN();
    depth.at(350, 300) = 0.0f;
  }
};

TEST(DnnDepthGate, OverlappingPeopleAtDifferentDepthsDoNotBleedIntoEachOther) {
  const TwoPeople s;
  const DepthGateParams p;
  const auto a = gate_box_by_depth(s.depth, s.box_a, p);
  const auto b = gate_box_by_depth(s.depth, s.box_b, p);
  ASSERT_TRUE(a && b);
  int64_t wrong = 0, a_count = 0, b_count = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const bool ia = a->at(u, v) != 0, ib = b->at(u, v) != 0;
      const bool valid = std::isfinite(s.depth.at(u, v)) && s.depth.at(u, v) > 0;
      const bool inside_a = u >= 190 && u < 310 && v >= 90 && v < 460;
      const bool inside_b = u >= 250 && u < 390 && v >= 70 && v < 460;
      wrong += ia != (s.in_a(u, v) && valid && inside_a);
      wrong += ib != (s.in_b(u, v) && valid && inside_b);
      a_count += ia, b_count += ib;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(a_count, 100 * 350 - 1);         // all of A but the NaN pixel
  EXPECT_EQ(b_count, 80 * 350 - 1);          // B's visible columns [300, 380) but the 0 pixel
  EXPECT_EQ(mask_bounding_box(*b).u0, 300);  // B's mask starts where A stops occluding it
}

TEST(DnnDepthGate, MedianIsOverValidPixelsAndNoDepthGivesNoMask) {
  DepthImage d(10, 10, std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(median_depth_m(d, {0, 0, 10, 10}));
  EXPECT_FALSE(gate_box_by_depth(d, {0, 0, 10, 10}, {}));
  d.at(1, 1) = 3.0f, d.at(2, 2) = 1.0f, d.at(3, 3) = 2.0f, d.at(4, 4) = 10.0f;
  EXPECT_DOUBLE_EQ(*median_depth_m(d, {0, 0, 10, 10}), 2.5);  // even count: mean of the middle
  EXPECT_DOUBLE_EQ(*median_depth_m(d, {0, 0, 4, 4}), 2.0);
  EXPECT_FALSE(median_depth_m(d, {0, 0, 10, 10}, nullptr, 5));  // too few valid pixels
  MaskImage within(10, 10, 0);
  within.at(4, 4) = 1;
  EXPECT_DOUBLE_EQ(*median_depth_m(d, {0, 0, 10, 10}, &within), 10.0);
  EXPECT_TRUE(clip_box({-5, -5, 8, 8}, 10, 10).width == 3);
  EXPECT_TRUE(clip_box({20, 0, 5, 5}, 10, 10).empty());
  const PixelBox core = core_box({10, 20, 100, 200}, 0.5);
  EXPECT_EQ(core.u0, 35);
  EXPECT_EQ(core.v0, 70);
  EXPECT_EQ(core.width, 50);
  EXPECT_EQ(core.height, 100);
  DepthGateParams bad;
  bad.core_fraction = 0.0;
  EXPECT_ERROR_HAS(bad.validate(), "core_fraction");
}

// ------------------------------------------------------------------ model files
TEST(DnnModelFiles, MissingFileSaysRunMakeModels) {
  const fs::path dir = temp_dir("missing");
  DnnSegmenterParams p;
  p.model_dir = dir.string();
  const std::string msg = test::error_of([&] { DnnSegmenter s(p); });
  EXPECT_NE(msg.find((dir / "centernet.pb").string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
  EXPECT_NE(msg.find("make models"), std::string::npos) << msg;
  SegmenterOptions o;
  o.model_dir = dir.string();
  EXPECT_ERROR_HAS(make_dnn_segmenter(o), "make models");
}

TEST(DnnModelFiles, TruncatedFileIsReportedAsTruncated) {
  const fs::path dir = temp_dir("truncated");
  // GraphDef field 1 (node), length 80, but only 3 bytes follow.
  write_bytes(dir / "centernet.pb", std::string("\x0a\x50\x0a\x01x", 5));
  DnnSegmenterParams p;
  p.model_dir = dir.string();
  const std::string msg = test::error_of([&] { DnnSegmenter s(p); });
  EXPECT_NE(msg.find((dir / "centernet.pb").string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  write_bytes(dir / "centernet.pb", "");
  EXPECT_ERROR_HAS(DnnSegmenter(p), "empty");
}

TEST(DnnModelFiles, AGraphTheImporterRejectsIsReportedWithTheFile) {
  const fs::path dir = temp_dir("rejected");
  // A well-formed GraphDef with one node of an op OpenCV does not know:
  // node { name: "x" op: "NoSuchOp" input: "y" }.
  const std::string node = std::string("\x0a\x01x\x12\x08NoSuchOp\x1a\x01y", 16);
  write_bytes(dir / "centernet.pb", std::string("\x0a") + char(node.size()) + node);
  DnnSegmenterParams p;
  p.model_dir = dir.string();
  const std::string msg = test::error_of([&] { DnnSegmenter s(p); });
  EXPECT_NE(msg.find((dir / "centernet.pb").string()), std::string::npos) << msg;
  EXPECT_TRUE(msg.find("importer") != std::string::npos ||
              msg.find("has no layer") != std::string::npos)
      << msg;
  // Not protobuf at all (wire type 7).
  write_bytes(dir / "centernet.pb", "\x0f\x0f\x0f");
  EXPECT_ERROR_HAS(DnnSegmenter(p), "not a TensorFlow GraphDef");
}

TEST(DnnModelFiles, RealModelCutInHalfOrSwappedIsRejectedNamingTheFile) {
  SKIP_WITHOUT_DNN_MODELS("the dnn back-end is not tested here");
  const fs::path dir = temp_dir("real");
  std::ifstream in(dnn_detector_model_path(default_model_dir()), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  write_bytes(dir / "centernet.pb", bytes.substr(0, bytes.size() / 2));
  DnnSegmenterParams p;
  p.model_dir = dir.string();
  EXPECT_ERROR_HAS(DnnSegmenter(p), "truncated");
  // The selfie graph where the detector belongs: it imports, but has not the detector's outputs.
  fs::copy_file(dnn_selfie_model_path(default_model_dir()), dir / "centernet.pb",
                fs::copy_options::overwrite_existing);
  EXPECT_ERROR_HAS(DnnSegmenter(p), "has no layer 'tower_0/Sigmoid'");
}

// ------------------------------------------------------------------ with the models
RgbdFrame frame_from(const RgbImage& rgb, float depth_m) {
  RgbdFrame f;
  f.rgb = rgb;
  f.depth_m = DepthImage(rgb.width, rgb.height, depth_m);
  f.intrinsics.width = rgb.width, f.intrinsics.height = rgb.height;
  f.intrinsics.cx = rgb.width / 2.0, f.intrinsics.cy = rgb.height / 2.0;
  return f;
}

double box_iou(const PixelBox& a, const PixelBox& b) {
  return intersection_over_union(
      {double(a.u0), double(a.v0), double(a.u0 + a.width), double(a.v0 + a.height), 1, 0},
      {double(b.u0), double(b.v0), double(b.u0 + b.width), double(b.v0 + b.height), 1, 0});
}

// The standing person in darknet's person.jpg (640 × 424), boxed by hand.
const PixelBox kPhotoPerson{188, 100, 86, 274};

TEST(DnnSegmenterModels, FindsThePersonInTheDarknetPhoto) {
  SKIP_WITHOUT_DNN_MODELS("the dnn back-end is not tested here");
  if (!fs::exists(kPersonPhoto)) GTEST_SKIP() << kPersonPhoto << " missing (apt install darknet)";
  DnnSegmenter seg;
  const RgbImage rgb = read_rgb_image(kPersonPhoto);
  ASSERT_EQ(rgb.width, 640);
  // Detector alone at a low threshold: exactly one person, and it is the right one.
  const auto boxes = seg.detect_people(rgb, 0.3);
  ASSERT_EQ(boxes.size(), 1u);
  const PixelBox found{int(boxes[0].x0), int(boxes[0].y0), int(boxes[0].x1 - boxes[0].x0),
                       int(boxes[0].y1 - boxes[0].y0)};
  EXPECT_GT(box_iou(found, kPhotoPerson), 0.75);
  EXPECT_GE(boxes[0].score, seg.default_score_threshold());
  // Full segmentation with a flat 3 m depth (the photo has none): one mask inside the box, most
  // of the person's core covered, the dog and the horse not.
  const auto people = seg.segment(frame_from(rgb, 3.0f));
  ASSERT_EQ(people.size(), 1u);
  const PersonMask& p = people[0];
  EXPECT_EQ(mask_bounding_box(p.mask).u0 >= p.box.u0, true);
  int64_t inside = 0, total = 0;
  const PixelBox core = core_box(kPhotoPerson, 0.5);
  for (int v = 0; v < rgb.height; ++v) {
    for (int u = 0; u < rgb.width; ++u) {
      if (!p.mask.at(u, v)) continue;
      ++total;
      inside += u >= p.box.u0 && u < p.box.u0 + p.box.width && v >= p.box.v0 &&
                v < p.box.v0 + p.box.height;
    }
  }
  EXPECT_EQ(inside, total);
  int64_t core_hits = 0;
  for (int v = core.v0; v < core.v0 + core.height; ++v)
    for (int u = core.u0; u < core.u0 + core.width; ++u) core_hits += p.mask.at(u, v) != 0;
  EXPECT_GT(core_hits, 0.6 * core.area());
  EXPECT_LT(total, 0.9 * p.box.area());  // the selfie mask trims the background in the box
  const Timings& t = seg.last_timings();
  EXPECT_GT(t.ms("detector"), 0.0);
  EXPECT_GT(t.ms("selfie"), 0.0);
  EXPECT_GE(t.total_ms(), t.ms("detector") + t.ms("selfie"));
  // The same masks from the boxes alone (a caller carrying boxes between detector runs).
  const auto again = seg.segment_boxes(frame_from(rgb, 3.0f), boxes);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].mask.data, p.mask.data);
  EXPECT_EQ(seg.last_timings().ms("detector"), 0.0);
  ScoredBox nan_box = boxes[0];
  nan_box.x1 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_ERROR_HAS(seg.segment_boxes(frame_from(rgb, 3.0f), {nan_box}), "non-finite");
}

// The calibration photos of docs/models.md: at the default threshold, the seven people on the
// beach of kite.jpg (all lower than row 480) are found and the kite in the sky (person score
// 0.37) is not; the photos without people give no person.
TEST(DnnSegmenterModels, DefaultThresholdSeparatesPeopleFromLookalikesInTheDarknetPhotos) {
  SKIP_WITHOUT_DNN_MODELS("the dnn back-end is not tested here");
  const std::string dir = "/usr/share/darknet/data/";
  if (!fs::exists(dir + "kite.jpg")) GTEST_SKIP() << dir << " missing (apt install darknet)";
  DnnSegmenter seg;
  const double t = seg.default_score_threshold();
  const auto beach = seg.detect_people(read_rgb_image(dir + "kite.jpg"), t);
  EXPECT_EQ(beach.size(), 7u);
  for (const ScoredBox& b : beach) EXPECT_GT(b.y0, 480.0) << b.x0 << ", " << b.y0;
  for (const char* name : {"dog.jpg", "horses.jpg", "giraffe.jpg", "eagle.jpg"}) {
    EXPECT_TRUE(seg.detect_people(read_rgb_image(dir + name), t).empty()) << name;
  }
}

TEST(DnnSegmenterModels, SelfieProbabilityIsHighOnThePersonAndLowOnTheSky) {
  SKIP_WITHOUT_DNN_MODELS("the dnn back-end is not tested here");
  if (!fs::exists(kPersonPhoto)) GTEST_SKIP() << kPersonPhoto << " missing (apt install darknet)";
  DnnSegmenter seg;
  const RgbImage rgb = read_rgb_image(kPersonPhoto);
  const std::vector<float> prob = seg.person_probability(rgb);
  ASSERT_EQ(prob.size(), static_cast<size_t>(rgb.pixels()));
  double torso = 0, sky = 0;
  int nt = 0, ns = 0;
  for (int v = 130; v < 230; ++v)
    for (int u = 205; u < 255; ++u) torso += prob[v * rgb.width + u], ++nt;
  for (int v = 0; v < 80; ++v)
    for (int u = 0; u < rgb.width; ++u) sky += prob[v * rgb.width + u], ++ns;
  EXPECT_GT(torso / nt, 0.7);
  EXPECT_LT(sky / ns, 0.05);
}

TEST(DnnSegmenterModels, DepthGatingSeparatesTwoPeopleAtDifferentDepthsInTheRealPhoto) {
  SKIP_WITHOUT_DNN_MODELS("the dnn back-end is not tested here");
  if (!fs::exists(kPersonPhoto)) GTEST_SKIP() << kPersonPhoto << " missing (apt install darknet)";
  DnnSegmenter seg;
  RgbdFrame f = frame_from(read_rgb_image(kPersonPhoto), 9.0f);
  // The person at 3 m but their left third at 6 m (as if someone else stood there): the mask
  // keeps only the 3 m part.
  for (int v = 0; v < f.depth_m.height; ++v)
    for (int u = 0; u < f.depth_m.width; ++u)
      f.depth_m.at(u, v) = u < 210 ? 6.0f : (u < 300 ? 3.0f : 9.0f);
  const auto people = seg.segment(f);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_GE(mask_bounding_box(people[0].mask).u0, 210);
}

TEST(DnnSegmenterModels, NoPeopleInAFlatImageAndBadFramesAreRejected) {
  SKIP_WITHOUT_DNN_MODELS("the dnn back-end is not tested here");
  DnnSegmenter seg;
  EXPECT_TRUE(seg.segment(frame_from(RgbImage(640, 480, 128), 3.0f)).empty());
  RgbdFrame bad = frame_from(RgbImage(640, 480, 128), 3.0f);
  bad.depth_m = DepthImage(320, 240, 3.0f);
  EXPECT_THROW(seg.segment(bad), Error);
  EXPECT_EQ(seg.name(), "dnn");
}

TEST(DnnSegmenterParams, RejectsOutOfRangeValues) {
  DnnSegmenterParams p;
  p.score_threshold = 1.5;
  EXPECT_ERROR_HAS(p.validate(), "score_threshold");
  p = {};
  p.max_people = 0;
  EXPECT_ERROR_HAS(p.validate(), "max_people");
  p = {};
  p.depth_gate.band_m = -1;
  EXPECT_ERROR_HAS(p.validate(), "band_m");
}

}  // namespace
}  // namespace rhap::perception

// PNG files through libpng: samples come back exactly as written (8-bit grey, colour and colour
// with alpha, 16-bit grey), colour reading converts grey, and bad files are refused naming them.
#include "rhap/io/image_codec.h"

#include <gtest/gtest.h>

#include <malloc.h>

#include <filesystem>
#include <fstream>

#include "rhap/core/error.h"
#include "support/error_text.h"

namespace rhap::io {
namespace {

std::string temp(const std::string& name) { return ::testing::TempDir() + "/rhap_png_" + name; }

cv::Mat pattern(int type) {
  cv::Mat m(7, 11, type);
  const int n = m.channels() * m.cols;
  for (int r = 0; r < m.rows; ++r)
    for (int i = 0; i < n; ++i) {
      if (m.depth() == CV_16U)
        m.ptr<uint16_t>(r)[i] = static_cast<uint16_t>(9973 * (r * n + i) % 65536);
      else
        m.ptr<uint8_t>(r)[i] = static_cast<uint8_t>(37 * (r * n + i) % 256);
    }
  return m;
}

TEST(ImageCodec, SamplesRoundTripExactly) {
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1}) {
    const cv::Mat m = pattern(type);
    const std::string path = temp("rt_" + std::to_string(type) + ".png");
    write_png(path, m);
    const cv::Mat back = read_png(path);
    ASSERT_EQ(back.type(), type);
    ASSERT_EQ(back.size(), m.size());
    EXPECT_EQ(cv::norm(back, m, cv::NORM_INF), 0.0) << type;
  }
}

TEST(ImageCodec, ColourReadingReplicatesGreyAndDropsAlpha) {
  const cv::Mat grey = pattern(CV_8UC1);
  write_png(temp("grey.png"), grey);
  const cv::Mat colour = read_png(temp("grey.png"), ImageChannels::kColour);
  ASSERT_EQ(colour.type(), CV_8UC3);
  EXPECT_EQ(colour.at<cv::Vec3b>(3, 4),
            cv::Vec3b(grey.at<uint8_t>(3, 4), grey.at<uint8_t>(3, 4), grey.at<uint8_t>(3, 4)));
  const cv::Mat bgra = pattern(CV_8UC4);
  write_png(temp("bgra.png"), bgra);
  const cv::Mat bgr = read_png(temp("bgra.png"), ImageChannels::kColour);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  const cv::Vec4b p = bgra.at<cv::Vec4b>(2, 5);
  EXPECT_EQ(bgr.at<cv::Vec3b>(2, 5), cv::Vec3b(p[0], p[1], p[2]));
}

TEST(ImageCodec, BadFilesAndImagesAreRefusedNamingThem) {
  EXPECT_ERROR_HAS(read_png(temp("missing.png")), "no such file");
  std::ofstream(temp("text.png")) << "not an image at all";
  EXPECT_ERROR_HAS(read_png(temp("text.png")), "not a PNG file");
  // A valid signature and a truncated header.
  std::ofstream(temp("cut.png"), std::ios::binary) << "\x89PNG\r\n\x1a\n\0\0\0\rIHDR";
  EXPECT_ERROR_HAS(read_png(temp("cut.png")), "cannot decode the PNG");
  EXPECT_ERROR_HAS(write_png(temp("float.png"), cv::Mat(3, 3, CV_32FC1, 0.0f)), "depth");
  EXPECT_ERROR_HAS(write_png("/nonexistent-dir/x.png", pattern(CV_8UC1)), "cannot write");
}

// Bytes the heap holds (glibc; 0 under the sanitizers, whose leak check covers this instead).
size_t heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

// Found by fuzzing: an error inside the pixel data (here the file ends half-way through it)
// leaked libpng's row pointers, 8 bytes per row.
TEST(ImageCodec, AnErrorInThePixelDataLeaksNothing) {
  const std::string path = temp("tall_cut.png");
  write_png(path, cv::Mat(1 << 19, 1, CV_8UC1, cv::Scalar(7)));
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  EXPECT_ERROR_HAS(read_png(path), "cannot decode the PNG");
  const size_t before = heap_bytes();
  for (int i = 0; i < 8; ++i) EXPECT_THROW(read_png(path), Error);
  EXPECT_LT(heap_bytes(), before + (8u << 20)) << "8 failed reads of 2^19 rows leaked";
}

}  // namespace
}  // namespace rhap::io

#include "support/image_file.h"

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rhap/core/error.h"

namespace rhap::perception {

RgbImage read_rgb_image(const std::string& path) {
  std::error_code ec;
  check(std::filesystem::is_regular_file(path, ec), path, "image file not found");
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot decode the image (" + e.msg + ")");
  }
  check(!bgr.empty(), path, "cannot decode the image (not a format OpenCV reads, or truncated)");
  RgbImage rgb(bgr.cols, bgr.rows);
  cv::Mat out(bgr.rows, bgr.cols, CV_8UC3, rgb.data.data());
  cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
  return rgb;
}

}  // namespace rhap::perception

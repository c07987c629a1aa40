#pragma once
// Row-major images owned by rhap, so that the library's public headers do not expose OpenCV:
// pixel (u, v) = (column, row), channel c at data[(v·width + u)·C + c]. RGB is stored R, G, B.
// Back-ends that use OpenCV wrap the buffer in a cv::Mat inside their .cc files.
#include <cstdint>
#include <vector>

namespace rhap::perception {

template <typename T, int C>
struct Image {
  static constexpr int kChannels = C;
  int width = 0;
  int height = 0;
  std::vector<T> data;  // width·height·C values

  Image() = default;
  Image(int w, int h, T fill = T{})
      : width(w), height(h), data(static_cast<size_t>(w) * h * C, fill) {}
  bool empty() const { return width == 0 || height == 0; }
  int64_t pixels() const { return static_cast<int64_t>(width) * height; }
  T& at(int u, int v, int c = 0) { return data[(static_cast<size_t>(v) * width + u) * C + c]; }
  const T& at(int u, int v, int c = 0) const {
    return data[(static_cast<size_t>(v) * width + u) * C + c];
  }
  bool same_size(int w, int h) const { return width == w && height == h; }
};

using RgbImage = Image<uint8_t, 3>;     // 8-bit R, G, B
using DepthImage = Image<float, 1>;     // metres along the optical axis; NaN or 0 = no return
using MaskImage = Image<uint8_t, 1>;    // 0 = outside, anything else = inside
using LabelImage = Image<uint16_t, 1>;  // 0 = background, k = instance k

// Integer pixel rectangle [u0, u0 + width) × [v0, v0 + height).
struct PixelBox {
  int u0 = 0, v0 = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  int64_t area() const { return empty() ? 0 : static_cast<int64_t>(width) * height; }
};

}  // namespace rhap::perception

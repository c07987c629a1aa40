#pragma once
// PNG files without OpenCV's image codecs, which bring ~120 shared libraries (GDAL, its formats,
// their dependencies) into every program that links them: libpng's simplified API reads and
// writes, pixels in a cv::Mat of OpenCV's layout (colour as B, G, R[, A]). Samples are passed
// through unchanged: an 8-bit file gives 8-bit samples, a 16-bit file 16-bit ones (no gamma
// conversion; a 16-bit file with alpha is composited onto black). Not installed: it shows
// OpenCV types.
#include <string>

#include <opencv2/core.hpp>

namespace rhap::io {

// Channels of an image read from a file.
enum class ImageChannels {
  kUnchanged,  // as stored: grey 1, grey + alpha 2, colour 3 (palette: 3 or 4), colour + alpha 4
  kColour,     // always 8-bit B, G, R (grey replicated, alpha dropped, 16-bit reduced to 8-bit)
};

// At most this many pixels (OpenCV's CV_IO_MAX_IMAGE_PIXELS): a header promising more is refused
// before anything is allocated.
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 30;

// Throws rhap::Error naming the file: missing, not a PNG, truncated or corrupt, over
// kMaxImagePixels or the memory limit (core/memory_limit.h).
cv::Mat read_png(const std::string& path, ImageChannels channels = ImageChannels::kUnchanged);
// 8-bit images of 1, 3 (B, G, R) or 4 (B, G, R, A) channels, or 16-bit single-channel ones.
// Throws rhap::Error naming the file when it cannot be written or the image is of another type.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace rhap::io

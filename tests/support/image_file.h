#pragma once
// Tests: reading photos (JPEG, PNG, … — whatever OpenCV's imgcodecs decodes) into rhap's RGB image,
// so that callers and tests need not include OpenCV. Decoded B, G, R is reordered to R, G, B.
#include <string>

#include "rhap/perception/image.h"

namespace rhap::perception {

// Throws rhap::Error naming the file when it is missing or cannot be decoded as an image.
RgbImage read_rgb_image(const std::string& path);

}  // namespace rhap::perception

#include "rhap/io/image_codec.h"

#include <png.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/core/memory_limit.h"
#include "rhap/io/output_files.h"

namespace rhap::io {
namespace {

// libpng reports errors through a callback that must not return: it records the message and
// jumps back to the setjmp in decode().
struct PngErrorSink {
  char message[256] = "unknown error";
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp text) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", text ? text : "unknown error");
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}  // e.g. an unknown ancillary chunk

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};

// What decode() hands back; filled only on success.
struct Decoded {
  cv::Mat image;
  std::string error;  // non-empty on failure
  // The row pointers libpng fills. Here, not a local of decode(): a local changed after the
  // setjmp has an indeterminate value after the longjmp (C 7.13.2.1), so an error in the pixel
  // data would leak it.
  std::vector<png_bytep> rows;
};

// The classic API, with the transforms that give OpenCV's IMREAD_UNCHANGED / IMREAD_COLOR layout
// and no gamma or colour-space conversion (an occupancy map's samples are numbers, not light).
// Only trivially destructible locals live across the setjmp.
void decode(FILE* file, ImageChannels channels, Decoded* out) {
  PngErrorSink sink;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  if (!png) {
    out->error = "libpng could not start";
    return;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    out->rows = {};
    out->image.release();
    out->error = sink.message;
    return;
  }
  png_set_user_limits(png, 1u << 30, 1u << 30);
  png_init_io(png, file);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  if (static_cast<int64_t>(width) * height > kMaxImagePixels) {
    std::snprintf(sink.message, sizeof sink.message,
                  "the PNG header promises %u x %u pixels; at most 2^30 are read", width, height);
    png_longjmp(png, 1);
  }
  const int colour_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (channels == ImageChannels::kColour) {
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    png_set_gray_to_rgb(png);
  }
  png_set_bgr(png);
  if (bit_depth == 16) png_set_swap(png);  // PNG is big-endian
  png_read_update_info(png, info);
  const int n = png_get_channels(png, info);
  const int depth = png_get_bit_depth(png, info) == 16 ? CV_16U : CV_8U;
  const size_t row_bytes = png_get_rowbytes(png, info);
  const uint64_t bytes = static_cast<uint64_t>(height) * row_bytes;
  if (bytes > memory_limit_bytes()) {
    std::snprintf(sink.message, sizeof sink.message,
                  "its %llu bytes of pixels exceed the memory limit (%llu bytes)",
                  static_cast<unsigned long long>(bytes),
                  static_cast<unsigned long long>(memory_limit_bytes()));
    png_longjmp(png, 1);
  }
  out->image.create(static_cast<int>(height), static_cast<int>(width), CV_MAKETYPE(depth, n));
  out->rows.resize(height);
  for (png_uint_32 r = 0; r < height; ++r) out->rows[r] = out->image.ptr(static_cast<int>(r));
  if (row_bytes > out->image.step[0]) {
    std::snprintf(sink.message, sizeof sink.message, "unexpected row size");
    png_longjmp(png, 1);
  }
  png_read_image(png, out->rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  out->rows = {};
}

}  // namespace

cv::Mat read_png(const std::string& path, ImageChannels channels) {
  std::error_code ec;
  check(std::filesystem::is_regular_file(path, ec), path, "no such file");
  std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  check(file != nullptr, path, "cannot be opened for reading");
  unsigned char signature[8] = {};
  check(std::fread(signature, 1, 8, file.get()) == 8 && png_sig_cmp(signature, 0, 8) == 0, path,
        "is not a PNG file (its first 8 bytes are not the PNG signature)");
  std::rewind(file.get());
  Decoded d;
  decode(file.get(), channels, &d);
  if (!d.error.empty()) throw Error(path + ": cannot decode the PNG: " + d.error);
  return d.image;
}

namespace {

// The classic API's writer, samples as given (no gamma chunk: they are numbers, not light);
// returns the error text, empty on success.
std::string encode(FILE* file, const cv::Mat& image, int colour_type, int bit_depth) {
  PngErrorSink sink;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  if (!png) return "libpng could not start";
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return sink.message;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), bit_depth, colour_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (colour_type & PNG_COLOR_MASK_COLOR) png_set_bgr(png);
  if (bit_depth == 16) png_set_swap(png);
  for (int r = 0; r < image.rows; ++r) png_write_row(png, image.ptr(r));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

}  // namespace

void write_png(const std::string& path, const cv::Mat& image) {
  check(!image.empty() && image.dims == 2, path, "cannot write an empty image");
  int colour_type = -1;
  const int bit_depth = image.depth() == CV_16U ? 16 : 8;
  if (image.depth() == CV_8U && image.channels() == 1) colour_type = PNG_COLOR_TYPE_GRAY;
  if (image.depth() == CV_8U && image.channels() == 3) colour_type = PNG_COLOR_TYPE_RGB;
  if (image.depth() == CV_8U && image.channels() == 4) colour_type = PNG_COLOR_TYPE_RGB_ALPHA;
  if (image.depth() == CV_16U && image.channels() == 1) colour_type = PNG_COLOR_TYPE_GRAY;
  if (colour_type < 0)
    throw Error(path + ": a PNG is written from 8-bit images of 1, 3 or 4 channels or 16-bit " +
                "single-channel ones; this one has OpenCV depth " + std::to_string(image.depth()) +
                " and " + std::to_string(image.channels()) + " channels");
  // Written under a temporary name and renamed: a failed write leaves no truncated file.
  write_file_atomically(path, [&](const std::string& temp) {
    std::unique_ptr<FILE, FileCloser> file(std::fopen(temp.c_str(), "wb"));
    check(file != nullptr, path,
          "cannot write the PNG (does the folder exist and is it writable?)");
    const std::string error = encode(file.get(), image, colour_type, bit_depth);
    check(error.empty(), path, "cannot write the PNG: " + error);
    check(std::fflush(file.get()) == 0, path, "cannot write the PNG (disk full?)");
    check(std::fclose(file.release()) == 0, path, "cannot write the PNG (disk full?)");
  });
}

}  // namespace rhap::io

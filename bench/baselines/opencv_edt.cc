#include "baselines/opencv_edt.h"

#include <opencv2/imgproc.hpp>

#include "rhap/core/error.h"

namespace rhap::bench {

void opencv_squared_edt(const grid::OccupancyGrid2& occupancy, grid::Grid<float, 2>* out) {
  const char* where = "opencv_squared_edt";
  check(out != nullptr, where, "output grid pointer is null");
  const grid::GridGeometry2& geo = occupancy.geometry();
  geo.validate(where);
  check(geo.voxel_size_m[0] == geo.voxel_size_m[1], where,
        "OpenCV's distance transform needs square voxels, got " + grid::describe(geo));
  if (!(out->geometry() == geo)) *out = grid::Grid<float, 2>(geo);
  const int rows = static_cast<int>(geo.size[1]);
  const int cols = static_cast<int>(geo.size[0]);
  // Row-major (ny, nx) like the grid; non-zero = free, so the distance is to the nearest zero.
  cv::Mat free_mask(rows, cols, CV_8U);
  for (int y = 0; y < rows; ++y) {
    const uint8_t* src = occupancy.data() + static_cast<int64_t>(y) * cols;
    uint8_t* dst = free_mask.ptr<uint8_t>(y);
    for (int x = 0; x < cols; ++x) dst[x] = src[x] == 0 ? 255 : 0;
  }
  cv::Mat dist(rows, cols, CV_32F, out->data());  // writes straight into the output grid
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  if (dist.data != reinterpret_cast<uchar*>(out->data())) {  // OpenCV chose to reallocate
    dist.copyTo(cv::Mat(rows, cols, CV_32F, out->data()));
  }
  const float scale = static_cast<float>(geo.voxel_size_m[0] * geo.voxel_size_m[0]);
  float* d = out->data();
  for (int64_t i = 0; i < out->count(); ++i) d[i] = d[i] * d[i] * scale;
}

}  // namespace rhap::bench

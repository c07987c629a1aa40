#include "rhap/io/rgbd_sequence.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "rhap/core/error.h"
#include "rhap/io/image_codec.h"
#include "rhap/io/output_files.h"

namespace rhap::io {
namespace {

constexpr const char* kHeader = "t_s,rgb,depth,labels,fx,fy,cx,cy,x_m,y_m,z_m,qw,qx,qy,qz,robot_q";
constexpr int kColumns = 16;

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

double number(const std::string& s, const std::string& where, const char* column) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  check(!s.empty() && end && *end == '\0' && std::isfinite(v), where,
        std::string(column) + " = '" + s + "' is not a finite number");
  return v;
}

// A PNG of the expected depth and channels (rhap::Error naming the file otherwise).
cv::Mat read_checked_png(const std::string& path, int depth, int channels) {
  const cv::Mat m = read_png(path);
  check(m.depth() == depth && m.channels() == channels, path,
        std::string("must be a ") + (depth == CV_8U ? "8" : "16") + "-bit " +
            (channels == 3 ? "colour" : "single-channel") + " PNG");
  return m;
}

}  // namespace

RgbdSequenceWriter::RgbdSequenceWriter(const std::string& folder) : folder_(folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  check(std::filesystem::is_directory(folder_), folder_, "cannot create the folder");
  uncaught_ = std::uncaught_exceptions();
  index_temp_ = temporary_prefix(folder_ + "/frames.csv") + "0";
  index_.open(index_temp_);
  check(index_.good(), folder_ + "/frames.csv", "cannot open for writing");
  index_ << kHeader << "\n";
}

RgbdSequenceWriter::~RgbdSequenceWriter() {
  if (closed_) return;
  if (std::uncaught_exceptions() == uncaught_) {
    try {
      close();
      return;
    } catch (...) {  // a destructor must not throw; callers who care call close()
    }
  }
  index_.close();
  std::error_code ec;
  std::filesystem::remove(index_temp_, ec);
  for (const std::string& image : images_) std::filesystem::remove(image, ec);
}

void RgbdSequenceWriter::close() {
  check(!closed_, folder_, "sequence closed twice");
  closed_ = true;
  const std::string path = folder_ + "/frames.csv";
  index_.close();
  std::error_code ec;
  if (index_.fail() || std::rename(index_temp_.c_str(), path.c_str()) != 0) {
    std::filesystem::remove(index_temp_, ec);
    throw Error(path + ": write failed");
  }
}

void RgbdSequenceWriter::add(const perception::RgbdFrame& f, const VecX& robot_q) {
  const std::string where = folder_ + "/frames.csv: frame " + std::to_string(count_);
  perception::validate(f);
  check(f.map_T_camera.has_value(), where, "has no camera pose");
  char name[32];
  std::snprintf(name, sizeof name, "%06d", count_);
  const std::string rgb = std::string(name) + "_rgb.png", depth = std::string(name) + "_depth.png";
  const int w = f.rgb.width, h = f.rgb.height;
  cv::Mat bgr(h, w, CV_8UC3);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      for (int c = 0; c < 3; ++c) bgr.at<cv::Vec3b>(v, u)[2 - c] = f.rgb.at(u, v, c);
  check(!closed_, where, "added after close()");
  images_.push_back(folder_ + "/" + rgb);
  write_png(images_.back(), bgr);
  cv::Mat mm(h, w, CV_16UC1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const float d = f.depth_m.at(u, v);
      const double r = std::isfinite(d) && d > 0 ? std::round(d * 1000.0) : 0.0;
      mm.at<uint16_t>(v, u) = r <= 65535.0 ? static_cast<uint16_t>(r) : 0;
    }
  images_.push_back(folder_ + "/" + depth);
  write_png(images_.back(), mm);
  std::string labels;
  if (!f.truth_instances.empty()) {
    labels = std::string(name) + "_labels.png";
    cv::Mat l(h, w, CV_16UC1);
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) l.at<uint16_t>(v, u) = f.truth_instances.at(u, v);
    images_.push_back(folder_ + "/" + labels);
    write_png(images_.back(), l);
  }
  const perception::PinholeIntrinsics& k = f.intrinsics;
  const Eigen::Quaterniond rot(f.map_T_camera->rotation());
  const Vec3 p = f.map_T_camera->translation();
  index_ << std::setprecision(17) << f.stamp_s() << "," << rgb << "," << depth << "," << labels
         << "," << k.fx << "," << k.fy << "," << k.cx << "," << k.cy << "," << p.x() << "," << p.y()
         << "," << p.z() << "," << rot.w() << "," << rot.x() << "," << rot.y() << "," << rot.z()
         << ",";
  for (int j = 0; j < robot_q.size(); ++j) index_ << (j ? " " : "") << robot_q[j];
  index_ << "\n";
  index_.flush();
  check(index_.good(), folder_ + "/frames.csv", "write failed");
  ++count_;
}

RgbdSequenceReader::RgbdSequenceReader(const std::string& folder) : folder_(folder) {
  const std::string path = folder_ + "/frames.csv";
  std::ifstream in(path);
  check(in.good(), path, "cannot open (a recorded sequence is a folder with frames.csv)");
  std::string line;
  check(static_cast<bool>(std::getline(in, line)), path, "is empty");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  check(line == kHeader, path, std::string("the header must be '") + kHeader + "'");
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = path + ": line " + std::to_string(n);
    const std::vector<std::string> c = split_csv(line);
    check(static_cast<int>(c.size()) == kColumns, where,
          "has " + std::to_string(c.size()) + " columns; " + std::to_string(kColumns) +
              " are needed");
    Row r;
    r.line = n;
    r.t_s = number(c[0], where, "t_s");
    check(!c[1].empty() && !c[2].empty(), where, "rgb and depth file names are required");
    r.rgb = c[1];
    r.depth = c[2];
    r.labels = c[3];
    r.intrinsics.fx = number(c[4], where, "fx");
    r.intrinsics.fy = number(c[5], where, "fy");
    r.intrinsics.cx = number(c[6], where, "cx");
    r.intrinsics.cy = number(c[7], where, "cy");
    const Vec3 t(number(c[8], where, "x_m"), number(c[9], where, "y_m"),
                 number(c[10], where, "z_m"));
    Eigen::Quaterniond q(number(c[11], where, "qw"), number(c[12], where, "qx"),
                         number(c[13], where, "qy"), number(c[14], where, "qz"));
    check(std::abs(q.norm() - 1.0) < 1e-6, where,
          "the quaternion (qw, qx, qy, qz) must have unit norm, has " + format_number(q.norm()));
    r.map_T_camera = perception::Isometry3::Identity();
    r.map_T_camera.linear() = q.normalized().toRotationMatrix();
    r.map_T_camera.translation() = t;
    std::istringstream qs(c[15]);
    std::vector<double> qv;
    std::string tok;
    while (qs >> tok) qv.push_back(number(tok, where, "robot_q"));
    r.robot_q = Eigen::Map<VecX>(qv.data(), static_cast<Eigen::Index>(qv.size()));
    if (!rows_.empty()) {
      check(r.t_s > rows_.back().t_s, where,
            "t_s = " + format_number(r.t_s) + " must be after the previous frame's " +
                format_number(rows_.back().t_s));
      check(r.robot_q.size() == rows_.back().robot_q.size(), where,
            "robot_q has " + std::to_string(r.robot_q.size()) + " values, the rows before " +
                std::to_string(rows_.back().robot_q.size()));
    }
    rows_.push_back(std::move(r));
  }
  check(!rows_.empty(), path, "lists no frames");
}

RgbdRecord RgbdSequenceReader::read(int i) const {
  check(i >= 0 && i < size(), folder_, "frame " + std::to_string(i) + " out of range");
  const Row& r = rows_[i];
  RgbdRecord out;
  perception::RgbdFrame& f = out.frame;
  const cv::Mat bgr = read_checked_png(folder_ + "/" + r.rgb, CV_8U, 3);
  const cv::Mat mm = read_checked_png(folder_ + "/" + r.depth, CV_16U, 1);
  const int w = bgr.cols, h = bgr.rows;
  check(mm.cols == w && mm.rows == h, folder_ + "/" + r.depth,
        "is " + std::to_string(mm.cols) + " x " + std::to_string(mm.rows) + ", its RGB image " +
            std::to_string(w) + " x " + std::to_string(h));
  f.rgb_stamp_s = f.depth_stamp_s = r.t_s;
  f.intrinsics = r.intrinsics;
  f.intrinsics.width = w;
  f.intrinsics.height = h;
  f.map_T_camera = r.map_T_camera;
  f.rgb = perception::RgbImage(w, h);
  f.depth_m = perception::DepthImage(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const cv::Vec3b px = bgr.at<cv::Vec3b>(v, u);
      for (int c = 0; c < 3; ++c) f.rgb.at(u, v, c) = px[2 - c];
      const uint16_t d = mm.at<uint16_t>(v, u);
      f.depth_m.at(u, v) = d == 0 ? NAN : static_cast<float>(d / 1000.0);
    }
  if (!r.labels.empty()) {
    const cv::Mat l = read_checked_png(folder_ + "/" + r.labels, CV_16U, 1);
    check(l.cols == w && l.rows == h, folder_ + "/" + r.labels,
          "differs in size from its RGB image");
    f.truth_instances = perception::LabelImage(w, h);
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) f.truth_instances.at(u, v) = l.at<uint16_t>(v, u);
  }
  try {
    perception::validate(f);
  } catch (const Error& e) {
    throw Error(folder_ + "/frames.csv: line " + std::to_string(r.line) + ": " + e.what());
  }
  out.robot_q = r.robot_q;
  return out;
}

}  // namespace rhap::io

#pragma once
// A recorded RGB-D sequence on disk, as a robot would log one: a folder with frames.csv and one
// image set per frame. frames.csv has the header
//   t_s,rgb,depth,labels,fx,fy,cx,cy,x_m,y_m,z_m,qw,qx,qy,qz,robot_q
// and one row per frame, times increasing: rgb an 8-bit colour PNG, depth a 16-bit PNG in
// millimetres (0 = no return), labels an optional 16-bit PNG of instance labels (simulator
// ground truth for the `truth` segmenter; empty when there is none), the pinhole intrinsics in
// pixels, the camera pose map_T_camera as a translation and a unit quaternion (camera axes: x
// right, y down, z forward), and robot_q the robot's configuration at the frame, space-separated
// (empty when not logged). File names are relative to the folder.
#include <fstream>
#include <string>
#include <vector>

#include "rhap/core/types.h"
#include "rhap/perception/rgbd_frame.h"

namespace rhap::io {

struct RgbdRecord {
  perception::RgbdFrame frame;
  VecX robot_q;  // empty when the sequence does not log it
};

class RgbdSequenceWriter {
 public:
  // Creates the folder when needed; throws rhap::Error when it cannot be written. frames.csv
  // is written under a temporary name and appears on close(), so a folder without frames.csv is
  // not a sequence; a writer destroyed while an exception unwinds the stack removes the images
  // it wrote and the temporary index: a failed run leaves no partial sequence.
  explicit RgbdSequenceWriter(const std::string& folder);
  // close() when not closed; see above when an exception unwinds.
  ~RgbdSequenceWriter();
  RgbdSequenceWriter(const RgbdSequenceWriter&) = delete;
  RgbdSequenceWriter& operator=(const RgbdSequenceWriter&) = delete;
  // Writes frames.csv into place (rhap::Error when that fails).
  void close();
  // Appends a frame (which must validate() and have a pose); depth is rounded to millimetres,
  // returns beyond 65.535 m and none at all are written as 0.
  void add(const perception::RgbdFrame& frame, const VecX& robot_q = {});
  int frames() const { return count_; }
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_;
  std::string index_temp_;           // frames.csv while it is written
  std::vector<std::string> images_;  // written so far
  std::ofstream index_;
  int count_ = 0;
  int uncaught_ = 0;  // std::uncaught_exceptions() at construction
  bool closed_ = false;
};

class RgbdSequenceReader {
 public:
  // Reads and checks frames.csv (header, numbers, unit quaternions, increasing times); throws
  // rhap::Error naming the file and row. Images are read frame by frame.
  explicit RgbdSequenceReader(const std::string& folder);
  int size() const { return static_cast<int>(rows_.size()); }
  double time_s(int i) const { return rows_.at(i).t_s; }
  // Frame i, checked against its intrinsics (validate()); rhap::Error names the image file.
  RgbdRecord read(int i) const;

 private:
  struct Row {
    double t_s = 0.0;
    std::string rgb, depth, labels;
    perception::PinholeIntrinsics intrinsics;
    perception::Isometry3 map_T_camera = perception::Isometry3::Identity();
    VecX robot_q;
    int line = 0;
  };
  std::string folder_;
  std::vector<Row> rows_;
};

}  // namespace rhap::io

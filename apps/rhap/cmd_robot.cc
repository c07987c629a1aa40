// rhap robot spherize ROBOT.urdf --out S.yaml: collision spheres fitted to the URDF's <collision>
// geometry (robot/spherize.h), written in rhap's sphere format, with per-link coverage and
// protrusion, and optionally a PNG of side and top views (geometry outlines and spheres).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "commands.h"
#include "output_path.h"
#include "rhap/core/error.h"
#include "rhap/core/timer.h"
#include "rhap/io/image_codec.h"
#include "rhap/io/output_files.h"
#include "rhap/robot/spherize.h"
#include "rhap/robot/urdf_robot.h"

namespace rhap::cli {
namespace {

struct SpherizeOptions {
  std::string urdf, out, png, like;
  robot::SpherizeParams params;
  bool json = false;
};

// `name`, `workspace_dim`, `base` and `joints` of an existing sphere file, as YAML lines.
std::string header_from(const std::string& path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(path + ": cannot open sphere YAML file");
  } catch (const YAML::Exception& e) {
    throw Error(path + ": malformed YAML: " + e.what());
  }
  check(doc.IsMap(), path, "expected a sphere file (a mapping)");
  std::string out;
  for (const char* key : {"name", "workspace_dim", "base", "joints"}) {
    if (!doc[key]) continue;
    YAML::Emitter e;
    e.SetMapFormat(YAML::Flow);
    e.SetSeqFormat(YAML::Flow);
    e << doc[key];
    out += std::string(key) + ": " + e.c_str() + "\n";
  }
  return out;
}

const cv::Scalar kColours[] = {{180, 119, 31},  {14, 127, 255},  {44, 160, 44},
                               {40, 39, 214},   {189, 103, 148}, {75, 86, 140},
                               {194, 119, 227}, {34, 189, 188},  {207, 190, 23}};

// Side (x–z) and top (x–y) views of the links at q0 in the robot's frame: the collision
// geometry's outlines in grey, the spheres as translucent discs in one colour per link.
void write_picture(const std::string& path, const std::string& title, const robot::UrdfRobot& robot,
                   const std::vector<robot::LinkGeometry>& geometry,
                   const std::vector<robot::LinkSpheres>& fits) {
  VecX q0 = VecX::Zero(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    q0[i] = std::clamp(0.0, robot.limits().lower[i], robot.limits().upper[i]);
  }
  const std::vector<robot::Pose3> poses = robot.link_poses(q0);
  struct Disc {
    Vec3 c;
    double r;
    int colour;
  };
  std::vector<std::pair<Vec3, Vec3>> segments;
  std::vector<Disc> discs;
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (size_t k = 0; k < geometry.size(); ++k) {
    const robot::Pose3& T = poses[robot.link_index(geometry[k].link)];
    for (const auto& shape : geometry[k].shapes) {
      for (const auto& [a, b] : shape.outline()) {
        segments.push_back({T * a, T * b});
        lo = lo.cwiseMin(T * a).cwiseMin(T * b);
        hi = hi.cwiseMax(T * a).cwiseMax(T * b);
      }
    }
    for (const auto& s : fits[k].spheres) {
      discs.push_back({T * s.centre_m, s.radius_m, static_cast<int>(k)});
      lo = lo.cwiseMin(T * s.centre_m - Vec3::Constant(s.radius_m));
      hi = hi.cwiseMax(T * s.centre_m + Vec3::Constant(s.radius_m));
    }
  }
  const int panel = 520, margin = 40, top = 50, legend_h = 22 * ((geometry.size() + 2) / 3) + 10;
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z(), 1e-3});
  const double scale = (panel - 2 * margin) / span;  // pixels per metre, both panels
  cv::Mat img(top + panel + legend_h, 2 * panel, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar ink(40, 40, 40);
  for (int view = 0; view < 2; ++view) {
    const int axis = view == 0 ? 2 : 1;  // vertical axis: z (side) or y (top)
    const int x0 = view * panel;
    // Each view centred in its panel.
    const int cx = (panel - 2 * margin - static_cast<int>((hi.x() - lo.x()) * scale)) / 2;
    const int cy = (panel - 2 * margin - static_cast<int>((hi[axis] - lo[axis]) * scale)) / 2;
    auto px = [&](const Vec3& p) {
      return cv::Point(x0 + margin + cx + static_cast<int>((p.x() - lo.x()) * scale),
                       top + panel - margin - cy - static_cast<int>((p[axis] - lo[axis]) * scale));
    };
    cv::Mat layer = img.clone();
    // Draw back to front: in the side view far y first, in the top view low z first.
    std::vector<Disc> order = discs;
    const int depth = view == 0 ? 1 : 2;
    std::sort(order.begin(), order.end(), [&](const Disc& a, const Disc& b) {
      return view == 0 ? a.c[depth] > b.c[depth] : a.c[depth] < b.c[depth];
    });
    for (const Disc& d : order) {
      cv::circle(layer, px(d.c), std::max(1, static_cast<int>(d.r * scale)),
                 kColours[d.colour % std::size(kColours)], -1, cv::LINE_AA);
    }
    cv::addWeighted(layer, 0.35, img, 0.65, 0.0, img);
    for (const Disc& d : discs) {
      cv::circle(img, px(d.c), std::max(1, static_cast<int>(d.r * scale)),
                 kColours[d.colour % std::size(kColours)], 1, cv::LINE_AA);
    }
    for (const auto& [a, b] : segments) cv::line(img, px(a), px(b), ink, 1, cv::LINE_AA);
    const std::string name = view == 0 ? "side view (x right, z up)" : "top view (x right, y up)";
    cv::putText(img, name, cv::Point(x0 + margin, top - 10), cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1,
                cv::LINE_AA);
    // A 0.1 m scale bar.
    const cv::Point s0(x0 + margin, top + panel - 15);
    cv::line(img, s0, s0 + cv::Point(static_cast<int>(0.1 * scale), 0), ink, 2);
    cv::putText(img, "0.1 m", s0 + cv::Point(static_cast<int>(0.1 * scale) + 6, 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  }
  cv::putText(img, title, cv::Point(margin, 22), cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1,
              cv::LINE_AA);
  for (size_t k = 0; k < geometry.size(); ++k) {
    const cv::Point at(margin + static_cast<int>(k % 3) * (2 * panel - 2 * margin) / 3,
                       top + panel + 12 + static_cast<int>(k / 3) * 22);
    cv::circle(img, at, 6, kColours[k % std::size(kColours)], -1, cv::LINE_AA);
    char label[160];
    std::snprintf(label, sizeof label, "%s: %zu spheres, %.1f %% covered", geometry[k].link.c_str(),
                  fits[k].spheres.size(), 100.0 * fits[k].coverage);
    cv::putText(img, label, at + cv::Point(12, 5), cv::FONT_HERSHEY_SIMPLEX, 0.42, ink, 1,
                cv::LINE_AA);
  }
  io::write_png(path, img);
}

int run_spherize(const SpherizeOptions& o) {
  check_output_folder(o.out, "--out");
  check_output_folder(o.png, "--png");
  check_distinct_outputs({{"--out", o.out}, {"--png", o.png}});
  // --like may be --out (the header is read before the file is replaced); the URDF may not.
  check_not_input(o.out, "--out", {{"urdf", o.urdf}});
  check_not_input(o.png, "--png", {{"urdf", o.urdf}, {"--like", o.like}});
  check(std::isfinite(o.params.tolerance_m) && o.params.tolerance_m > 0, "--tolerance",
        "must be > 0 m, got " + format_number(o.params.tolerance_m));
  check(o.params.target_coverage > 0 && o.params.target_coverage <= 1, "--coverage",
        "must be in (0, 1], got " + format_number(o.params.target_coverage));
  check(o.params.max_spheres_per_link >= 1, "--max-spheres", "must be >= 1");
  o.params.validate("rhap robot spherize");
  Stopwatch sw;
  const std::vector<robot::LinkGeometry> geometry = robot::read_collision_geometry(o.urdf);
  const robot::Spherizer spherizer(o.params);
  const std::vector<robot::LinkSpheres> fits = spherizer.fit(geometry);
  const double fit_ms = sw.elapsed_ms();
  const std::string header = o.like.empty() ? std::string() : header_from(o.like);
  char comment[512];
  std::snprintf(comment, sizeof comment,
                "Collision spheres of %s fitted by `rhap robot spherize` (tolerance %s m, target "
                "coverage %s,\nat most %d spheres per link); centres in the link frame, metres.",
                o.urdf.c_str(), format_number(o.params.tolerance_m).c_str(),
                format_number(o.params.target_coverage).c_str(), o.params.max_spheres_per_link);
  const std::string yaml = robot::spheres_yaml(fits, header, comment);
  // The file must read back as this URDF's sphere model.
  std::ifstream urdf_in(o.urdf, std::ios::binary);
  const std::string urdf_xml((std::istreambuf_iterator<char>(urdf_in)),
                             std::istreambuf_iterator<char>());
  const robot::UrdfRobot robot = robot::UrdfRobot::parse(urdf_xml, yaml, o.urdf, o.out);
  // The sphere file and the picture appear together once both are written.
  io::OutputFiles files;
  files.write(o.out, [&](const std::string& temp) {
    std::ofstream out(temp);
    out << yaml;
    out.close();
    if (!out) throw Error(o.out + ": cannot write the sphere file");
  });
  if (!o.png.empty()) {
    files.write(o.png, [&](const std::string& temp) {
      write_picture(temp,
                    "collision spheres of " + o.urdf + " (tolerance " +
                        format_number(o.params.tolerance_m) + " m)",
                    robot, geometry, fits);
    });
  }
  files.commit();
  int total = 0;
  double worst_protrusion = 0.0, min_coverage = 1.0;
  for (const auto& f : fits) {
    total += static_cast<int>(f.spheres.size());
    worst_protrusion = std::max(worst_protrusion, f.max_protrusion_m);
    min_coverage = std::min(min_coverage, f.coverage);
  }
  if (o.json) {
    nlohmann::json links = nlohmann::json::array();
    for (const auto& f : fits) {
      links.push_back({{"link", f.link},
                       {"shapes", f.shapes},
                       {"spheres", f.spheres.size()},
                       {"volume_m3", f.volume_m3},
                       {"coverage", f.coverage},
                       {"max_protrusion_m", f.max_protrusion_m}});
    }
    nlohmann::json j = {{"urdf", o.urdf},
                        {"out", o.out},
                        {"tolerance_m", o.params.tolerance_m},
                        {"target_coverage", o.params.target_coverage},
                        {"max_spheres_per_link", o.params.max_spheres_per_link},
                        {"links", links},
                        {"total_spheres", total},
                        {"min_coverage", min_coverage},
                        {"max_protrusion_m", worst_protrusion},
                        {"fit_ms", fit_ms}};
    if (!o.png.empty()) j["png"] = o.png;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s: %zu links with collision geometry, tolerance %s m\n", o.urdf.c_str(),
              fits.size(), format_number(o.params.tolerance_m).c_str());
  std::printf("  %-20s %6s %8s %12s %9s %15s\n", "link", "shapes", "spheres", "volume_m3",
              "coverage", "protrusion_mm");
  for (const auto& f : fits) {
    std::printf("  %-20s %6d %8zu %12.6f %8.1f%% %15.2f\n", f.link.c_str(), f.shapes,
                f.spheres.size(), f.volume_m3, 100.0 * f.coverage, 1000.0 * f.max_protrusion_m);
  }
  std::printf("  total %d spheres, lowest coverage %.1f%%, largest protrusion %.2f mm (%.0f ms)\n",
              total, 100.0 * min_coverage, 1000.0 * worst_protrusion, fit_ms);
  std::printf("  wrote %s%s%s\n", o.out.c_str(), o.png.empty() ? "" : " and ", o.png.c_str());
  return 0;
}

}  // namespace

Command add_robot(CLI::App& root) {
  auto o = std::make_shared<SpherizeOptions>();
  CLI::App* robot_app = root.add_subcommand("robot", "Robot models: collision-sphere fitting");
  robot_app->require_subcommand(1);
  CLI::App* app = robot_app->add_subcommand(
      "spherize",
      "Fit collision spheres to a URDF's <collision> geometry (box, cylinder, sphere, .stl mesh) "
      "and write them in rhap's sphere format (read by plan --robot X.urdf --spheres S.yaml). "
      "Each sphere reaches at most --tolerance outside the geometry; per link it prints the "
      "sphere count, the covered fraction of the volume (Monte Carlo) and the largest protrusion");
  app->add_option("urdf", o->urdf, "URDF file; .stl meshes are read relative to its folder")
      ->required();
  app->add_option("--out", o->out, "write the sphere YAML here")->required();
  app->add_option("--png", o->png, "write side and top views of geometry and spheres (PNG)");
  app->add_option("--tolerance", o->params.tolerance_m,
                  "largest distance a sphere may reach outside the geometry, metres (> 0)");
  app->add_option("--coverage", o->params.target_coverage,
                  "stop adding spheres to a link once this fraction of its interior samples is "
                  "covered, in (0, 1]");
  app->add_option("--max-spheres", o->params.max_spheres_per_link,
                  "at most this many spheres per link");
  app->add_option("--like", o->like,
                  "copy name, workspace_dim, base and joints from this sphere file (e.g. a planar "
                  "base)");
  app->add_flag("--json", o->json, "print the per-link summary as JSON");
  return {app, [o] { return run_spherize(*o); }};
}

}  // namespace rhap::cli

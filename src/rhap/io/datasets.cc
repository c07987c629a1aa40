#include "rhap/io/datasets.h"

#include <Eigen/LU>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>

#include "rhap/core/error.h"
#include "rhap/io/output_files.h"
#include "rhap/io/yaml_util.h"

namespace rhap::io {
namespace {

std::string at_line(const std::string& path, int line) { return path + ":" + std::to_string(line); }

std::ifstream open_text(const std::string& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path + ": " + what + " file not found");
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(path + ": is a directory, not a " + std::string(what) + " file");
  }
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the " + std::string(what) + " file for reading");
  return in;
}

// Reads lines, stripping a trailing '\r'; calls f(text, 1-based line number).
template <typename F>
void for_each_line(std::istream& in, F&& f) {
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    f(line, number);
  }
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; }

bool comment(const std::string& s) {
  const size_t i = s.find_first_not_of(" \t");
  return i != std::string::npos && s[i] == '#';
}

std::vector<std::string> split_ws(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string token;
  while (in >> token) out.push_back(token);
  return out;
}

// A finite number that uses the whole token.
double parse_number(const std::string& token, const std::string& where, const char* field) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') {
    throw Error(where + ": field '" + field + "' is not a number ('" + token + "')");
  }
  if (!std::isfinite(v) || errno == ERANGE) {
    throw Error(where + ": field '" + field + "' is not finite ('" + token + "')");
  }
  return v;
}

int to_id(double v, const std::string& where) {
  if (v != std::floor(v) || std::abs(v) > 2.0e9) {
    throw Error(where + ": person id " + std::to_string(v) + " is not an integer");
  }
  return static_cast<int>(v);
}

// Collects rows into tracks with the duplicate / ordering rules of the header.
class TrackBuilder {
 public:
  explicit TrackBuilder(std::string path) : path_(std::move(path)) {}

  void add(int id, double t_s, const Vec2& p, int line) {
    const std::string where = at_line(path_, line);
    auto [it, inserted] = index_.try_emplace(id, dataset_.tracks.size());
    if (inserted) {
      dataset_.tracks.push_back({id, {}, {}});
      last_line_.push_back(0);
    }
    TrackRecord& track = dataset_.tracks[it->second];
    int& last_line = last_line_[it->second];
    if (!track.times_s.empty()) {
      const double last = track.times_s.back();
      if (t_s == last) {
        if (p == track.positions_m.back()) return;  // exact duplicate row: kept once
        throw Error(where + ": person " + std::to_string(id) + " at t=" + std::to_string(t_s) +
                    " s appears again with a different position (" + std::to_string(p.x()) + ", " +
                    std::to_string(p.y()) + ") vs (" +
                    std::to_string(track.positions_m.back().x()) + ", " +
                    std::to_string(track.positions_m.back().y()) + ") on line " +
                    std::to_string(last_line));
      }
      if (t_s < last) {
        throw Error(where + ": person " + std::to_string(id) + " goes back in time (t=" +
                    std::to_string(t_s) + " s after t=" + std::to_string(last) + " s on line " +
                    std::to_string(last_line) + "); rows of one person must be in time order");
      }
    }
    track.times_s.push_back(t_s);
    track.positions_m.push_back(p);
    last_line = line;
  }

  Dataset finish(double frame_period_s) {
    dataset_.name = std::filesystem::path(path_).stem().string();
    dataset_.frame_period_s = frame_period_s;
    return std::move(dataset_);
  }

 private:
  std::string path_;
  Dataset dataset_;
  std::unordered_map<int, size_t> index_;
  std::vector<int> last_line_;
};

void check_frame_period(const std::string& path, double frame_period_s) {
  check(std::isfinite(frame_period_s) && frame_period_s > 0.0, path,
        "frame_period_s must be > 0 (got " + std::to_string(frame_period_s) + ")");
}

double json_number(const nlohmann::json& track, const char* key, const std::string& where) {
  const auto it = track.find(key);
  if (it == track.end()) {
    throw Error(where + ": track record lacks \"" + key + "\" (needs \"f\", \"p\", \"x\", \"y\")");
  }
  if (!it->is_number()) {
    throw Error(where + ": track field \"" + key + "\" is not a number (" + it->dump() + ")");
  }
  const double v = it->get<double>();
  if (!std::isfinite(v)) throw Error(where + ": track field \"" + key + "\" is not finite");
  return v;
}

// Rows of `n` whitespace-separated numbers (comments and blank lines skipped).
std::vector<std::vector<double>> read_number_rows(const std::string& path, size_t n,
                                                  const char* what,
                                                  const std::vector<const char*>& names) {
  std::ifstream in = open_text(path, what);
  std::vector<std::vector<double>> rows;
  for_each_line(in, [&](const std::string& line, int number) {
    if (blank(line) || comment(line)) return;
    const std::string where = at_line(path, number);
    const std::vector<std::string> tokens = split_ws(line);
    if (tokens.size() != n) {
      throw Error(where + ": expected " + std::to_string(n) + " numbers per line, got " +
                  std::to_string(tokens.size()));
    }
    std::vector<double> row;
    for (size_t i = 0; i < n; ++i) row.push_back(parse_number(tokens[i], where, names[i]));
    rows.push_back(std::move(row));
  });
  return rows;
}

}  // namespace

Dataset read_atlas_ndjson(const std::string& path, double frame_period_s) {
  check_frame_period(path, frame_period_s);
  std::ifstream in = open_text(path, "ATLAS ndjson");
  TrackBuilder builder(path);
  for_each_line(in, [&](const std::string& line, int number) {
    if (blank(line)) return;
    const std::string where = at_line(path, number);
    nlohmann::json record;
    try {
      record = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {  // malformed, or a number out of range
      throw Error(where + ": not valid JSON (" + std::string(e.what()) + ")");
    }
    if (!record.is_object() || record.size() != 1) {
      throw Error(where +
                  ": expected one object with a single record key such as "
                  "{\"track\": {...}}");
    }
    const std::string kind = record.begin().key();
    if (kind == "scene" || kind == "map" || kind == "surface" || kind == "surf_class") return;
    if (kind != "track") {
      throw Error(where + ": unknown record type \"" + kind +
                  "\"; allowed: track, scene, map, surface, surf_class");
    }
    const nlohmann::json& track = record.begin().value();
    if (!track.is_object()) throw Error(where + ": \"track\" is not an object");
    for (const auto& [key, value] : track.items()) {
      (void)value;
      if (key == "prediction_number") {
        throw Error(where +
                    ": track row has \"prediction_number\": this is a prediction file, "
                    "not a dataset");
      }
      if (key != "f" && key != "p" && key != "x" && key != "y" && key != "scene_id") {
        throw Error(where + ": unknown track field \"" + key + "\"; allowed: f, p, x, y, scene_id");
      }
    }
    const double f = json_number(track, "f", where);
    const int id = to_id(json_number(track, "p", where), where);
    const Vec2 p(json_number(track, "x", where), json_number(track, "y", where));
    builder.add(id, f * frame_period_s, p, number);
  });
  return builder.finish(frame_period_s);
}

Dataset read_eth_txt(const std::string& path, double frame_period_s) {
  check_frame_period(path, frame_period_s);
  std::ifstream in = open_text(path, "ETH/UCY text");
  TrackBuilder builder(path);
  for_each_line(in, [&](const std::string& line, int number) {
    if (blank(line)) return;
    const std::string where = at_line(path, number);
    const std::vector<std::string> tokens = split_ws(line);
    if (tokens.size() != 4) {
      throw Error(where + ": expected 4 columns `frame id x y`, got " +
                  std::to_string(tokens.size()));
    }
    const double f = parse_number(tokens[0], where, "frame");
    const int id = to_id(parse_number(tokens[1], where, "id"), where);
    const Vec2 p(parse_number(tokens[2], where, "x"), parse_number(tokens[3], where, "y"));
    builder.add(id, f * frame_period_s, p, number);
  });
  return builder.finish(frame_period_s);
}

Dataset read_csv_tracks(const std::string& path) {
  std::ifstream in = open_text(path, "CSV track");
  TrackBuilder builder(path);
  bool header_seen = false;
  for_each_line(in, [&](const std::string& line, int number) {
    if (blank(line)) return;
    const std::string where = at_line(path, number);
    std::string compact;
    for (char c : line) {
      if (c != ' ' && c != '\t') compact.push_back(c);
    }
    if (!header_seen) {
      if (compact != "t_s,id,x_m,y_m") {
        throw Error(where + ": expected the header `t_s,id,x_m,y_m`, got `" + line + "`");
      }
      header_seen = true;
      return;
    }
    std::vector<std::string> fields;
    std::string field;
    std::istringstream s(compact);
    while (std::getline(s, field, ',')) fields.push_back(field);
    if (!compact.empty() && compact.back() == ',') fields.push_back("");
    if (fields.size() != 4) {
      throw Error(where + ": expected 4 comma-separated columns t_s,id,x_m,y_m, got " +
                  std::to_string(fields.size()));
    }
    const double t = parse_number(fields[0], where, "t_s");
    const int id = to_id(parse_number(fields[1], where, "id"), where);
    const Vec2 p(parse_number(fields[2], where, "x_m"), parse_number(fields[3], where, "y_m"));
    builder.add(id, t, p, number);
  });
  if (!header_seen) throw Error(path + ": empty CSV; expected the header `t_s,id,x_m,y_m`");
  return builder.finish(0.0);
}

void write_csv_tracks(const std::string& path, const Dataset& dataset) {
  struct Row {
    double t;
    int id;
    Vec2 p;
  };
  std::vector<Row> rows;
  for (const TrackRecord& t : dataset.tracks)
    for (size_t k = 0; k < t.times_s.size(); ++k)
      rows.push_back({t.times_s[k], t.id, t.positions_m[k]});
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.t < b.t || (a.t == b.t && a.id < b.id);
  });
  write_file_atomically(path, [&](const std::string& temp) {
    std::ofstream out(temp);
    check(out.good(), path, "cannot open for writing");
    out << "t_s,id,x_m,y_m\n";
    char buf[96];
    for (const Row& r : rows) {
      std::snprintf(buf, sizeof buf, "%.4f,%d,%.4f,%.4f\n", r.t, r.id, r.p.x(), r.p.y());
      out << buf;
    }
    out.close();
    check(out.good(), path, "write failed");
  });
}

void write_points(const std::string& path, const std::vector<Vec2>& points,
                  const std::string& comment) {
  write_file_atomically(path, [&](const std::string& temp) {
    std::ofstream out(temp);
    check(out.good(), path, "cannot open for writing");
    if (!comment.empty()) out << "# " << comment << "\n";
    char buf[64];
    for (const Vec2& p : points) {
      std::snprintf(buf, sizeof buf, "%.4f %.4f\n", p.x(), p.y());
      out << buf;
    }
    out.close();
    check(out.good(), path, "write failed");
  });
}

std::vector<Vec2> read_points(const std::string& path) {
  std::vector<Vec2> out;
  for (const auto& r : read_number_rows(path, 2, "points", {"x", "y"}))
    out.emplace_back(r[0], r[1]);
  return out;
}

std::vector<prediction::PointObstacle> read_point_obstacles(const std::string& path) {
  std::vector<prediction::PointObstacle> out;
  std::ifstream in = open_text(path, "point obstacles");
  for_each_line(in, [&](const std::string& line, int number) {
    if (blank(line) || comment(line)) return;
    const std::string where = at_line(path, number);
    const std::vector<std::string> tokens = split_ws(line);
    if (tokens.size() != 3) {
      throw Error(where + ": expected 3 numbers `x y radius`, got " +
                  std::to_string(tokens.size()));
    }
    prediction::PointObstacle o;
    o.centre_m = Vec2(parse_number(tokens[0], where, "x"), parse_number(tokens[1], where, "y"));
    o.radius_m = parse_number(tokens[2], where, "radius");
    if (o.radius_m <= 0.0) throw Error(where + ": radius must be > 0 (got " + tokens[2] + ")");
    out.push_back(o);
  });
  return out;
}

Eigen::Matrix3d read_homography(const std::string& path) {
  const auto rows = read_number_rows(path, 3, "homography", {"h0", "h1", "h2"});
  if (rows.size() != 3) {
    throw Error(path + ": a homography has 3 rows of 3 numbers, got " +
                std::to_string(rows.size()) + " rows");
  }
  Eigen::Matrix3d H;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) H(r, c) = rows[r][c];
  }
  const double scale = H.norm();
  if (!(std::abs(H.determinant()) > 1e-12 * scale * scale * scale)) {
    throw Error(path + ": the homography is singular (det " + std::to_string(H.determinant()) +
                ")");
  }
  return H;
}

Vec2 apply_homography(const Eigen::Matrix3d& H, const Vec2& uv) {
  const Eigen::Vector3d w = H * Eigen::Vector3d(uv.x(), uv.y(), 1.0);
  check(std::abs(w.z()) > 0.0, "apply_homography", "point maps to infinity");
  return w.head<2>() / w.z();
}

AtlasDatasetConfig read_atlas_dataset_config(const std::string& path) {
  const YAML::Node root = YamlReader::load_file(path);
  YamlReader top(path, "");
  top.check_keys(root, {"dataset", "benchmark"});
  AtlasDatasetConfig c;
  const YamlReader ds = top.child("dataset");
  const YAML::Node d = root["dataset"];
  ds.check_keys(d, {"name", "data", "frequency", "annotation interval", "goals", "map"});
  c.name = ds.text(d, "name");
  c.frequency_hz = ds.number(d, "frequency");
  if (!(c.frequency_hz > 0.0)) ds.fail("frequency", "must be > 0");
  c.annotation_interval = static_cast<int>(ds.integer(d, "annotation interval"));
  if (c.annotation_interval < 1) ds.fail("annotation interval", "must be >= 1");
  const YamlReader bs = top.child("benchmark");
  bs.check_keys(root["benchmark"], {"setup"});
  const YamlReader ss = bs.child("setup");
  const YAML::Node s = root["benchmark"]["setup"];
  ss.check_keys(
      s, {"interpolate", "smooth", "downsample", "downsample rate", "downsample map",
          "downsample map rate", "added_noise_sigma", "observation period", "prediction horizon"});
  const auto flag = [&](const char* key) {
    if (!s[key] || !s[key].IsScalar()) ss.fail(key, "expected true or false");
    try {
      return s[key].as<bool>();
    } catch (const YAML::Exception&) {
      ss.fail(key, "expected true or false");
    }
  };
  c.interpolate = flag("interpolate");
  c.smooth = static_cast<int>(ss.integer(s, "smooth"));
  if (c.smooth < 0) ss.fail("smooth", "must be >= 0");
  c.downsample = flag("downsample");
  c.downsample_rate = static_cast<int>(ss.integer(s, "downsample rate"));
  if (c.downsample_rate < 1) ss.fail("downsample rate", "must be >= 1");
  c.observation_period = static_cast<int>(ss.integer(s, "observation period"));
  c.prediction_horizon = static_cast<int>(ss.integer(s, "prediction horizon"));
  if (c.observation_period < 1) ss.fail("observation period", "must be >= 1");
  if (c.prediction_horizon < 1) ss.fail("prediction horizon", "must be >= 1");
  return c;
}

prediction::ProtocolParams atlas_protocol(const AtlasDatasetConfig& config) {
  if (config.smooth > 1 && config.smooth % 2 == 0) {
    throw Error("atlas config '" + config.name + "': smooth " + std::to_string(config.smooth) +
                " is even; rhap's centred moving average needs an odd window");
  }
  prediction::ProtocolParams p;
  p.step_s = config.step_s();
  p.resampling = prediction::Resampling::kAtlasBins;
  p.downsample = config.downsample && config.downsample_rate > 1;
  p.max_gap_s = config.interpolate ? 4.0 : 0.0;
  p.smoothing = config.smooth > 1 ? prediction::Smoothing::kCentred : prediction::Smoothing::kNone;
  p.smoothing_points = config.smooth > 1 ? config.smooth : 1;
  p.observation_steps = config.observation_period;
  p.horizon_steps = {config.prediction_horizon};
  return p;
}

}  // namespace rhap::io

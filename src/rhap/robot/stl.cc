#include "rhap/robot/stl.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <Eigen/Geometry>

#include "rhap/core/error.h"

namespace rhap::robot {
namespace {

float read_f32(const char* p) {
  uint32_t u = 0;
  for (int i = 3; i >= 0; --i) u = (u << 8) | static_cast<unsigned char>(p[i]);
  float f = 0;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

void put_f32(std::string* out, float f) {
  uint32_t u = 0;
  std::memcpy(&u, &f, sizeof u);
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((u >> (8 * i)) & 0xff));
}

std::vector<Triangle> parse_binary(const std::string& bytes, uint32_t count,
                                   const std::string& where) {
  std::vector<Triangle> out(count);
  for (uint32_t t = 0; t < count; ++t) {
    const char* p = bytes.data() + 84 + 50 * size_t{t} + 12;  // skip the normal
    Vec3* v[3] = {&out[t].a, &out[t].b, &out[t].c};
    for (int k = 0; k < 3; ++k) {
      *v[k] = Vec3(read_f32(p + 12 * k), read_f32(p + 12 * k + 4), read_f32(p + 12 * k + 8));
      check(v[k]->allFinite(), where, "facet " + std::to_string(t) + " has a non-finite vertex");
    }
  }
  return out;
}

std::vector<Triangle> parse_ascii(const std::string& bytes, const std::string& where) {
  std::istringstream in(bytes);
  std::string word;
  std::vector<Vec3> vertices;
  int line_facets = 0;
  while (in >> word) {
    if (word == "vertex") {
      double x, y, z;
      check(static_cast<bool>(in >> x >> y >> z), where,
            "ASCII STL: 'vertex' must be followed by three numbers (vertex " +
                std::to_string(vertices.size()) + ")");
      check(std::isfinite(x) && std::isfinite(y) && std::isfinite(z), where,
            "ASCII STL: non-finite vertex " + std::to_string(vertices.size()));
      vertices.emplace_back(x, y, z);
    } else if (word == "endfacet") {
      ++line_facets;
      check(vertices.size() == 3 * static_cast<size_t>(line_facets), where,
            "ASCII STL: facet " + std::to_string(line_facets - 1) +
                " does not have exactly three vertices");
    }
  }
  check(vertices.size() % 3 == 0 && vertices.size() == 3 * static_cast<size_t>(line_facets), where,
        "ASCII STL: truncated (a facet without 'endfacet')");
  std::vector<Triangle> out(vertices.size() / 3);
  for (size_t t = 0; t < out.size(); ++t) {
    out[t] = {vertices[3 * t], vertices[3 * t + 1], vertices[3 * t + 2]};
  }
  return out;
}

}  // namespace

std::vector<Triangle> parse_stl(const std::string& bytes, const std::string& where) {
  if (bytes.size() >= 84) {
    uint32_t count = 0;
    for (int i = 3; i >= 0; --i) count = (count << 8) | static_cast<unsigned char>(bytes[80 + i]);
    if (bytes.size() == 84 + 50 * uint64_t{count}) {
      check(count > 0, where, "binary STL without facets");
      return parse_binary(bytes, count, where);
    }
  }
  const size_t first = bytes.find_first_not_of(" \t\r\n");
  check(first != std::string::npos && bytes.compare(first, 5, "solid") == 0, where,
        "not an STL file (binary: size must be 84 + 50 x facet count; ASCII: must start with "
        "'solid')");
  std::vector<Triangle> out = parse_ascii(bytes, where);
  check(!out.empty(), where, "ASCII STL without facets");
  return out;
}

std::vector<Triangle> read_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open STL file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_stl(ss.str(), path);
}

void write_stl(const std::string& path, const std::vector<Triangle>& triangles) {
  std::string out(80, '\0');
  const std::string header = "rhap binary STL";
  out.replace(0, header.size(), header);
  const uint32_t n = static_cast<uint32_t>(triangles.size());
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((n >> (8 * i)) & 0xff));
  for (const Triangle& t : triangles) {
    Vec3 normal = (t.b - t.a).cross(t.c - t.a);
    if (normal.norm() > 0) normal.normalize();
    for (const Vec3* v : std::initializer_list<const Vec3*>{&normal, &t.a, &t.b, &t.c}) {
      for (int k = 0; k < 3; ++k) put_f32(&out, static_cast<float>((*v)[k]));
    }
    out.append(2, '\0');
  }
  std::ofstream file(path, std::ios::binary);
  file << out;
  if (!file) throw Error(path + ": cannot write STL file");
}

std::vector<Triangle> box_triangles(const Vec3& size_m) {
  const Vec3 h = 0.5 * size_m;
  auto v = [&](int i) {
    return Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  };
  // Each face as two triangles, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Triangle> out;
  for (const auto& f : faces) {
    out.push_back({v(f[0]), v(f[1]), v(f[2])});
    out.push_back({v(f[0]), v(f[2]), v(f[3])});
  }
  return out;
}

}  // namespace rhap::robot

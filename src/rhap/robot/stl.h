#pragma once
// STL triangle meshes: binary (80-byte header, uint32 count, 50 bytes per facet: normal, three
// vertices as little-endian float32, uint16 attribute) and ASCII (`solid … facet normal …
// outer loop vertex x y z ×3 endloop endfacet … endsolid`). A file is binary when its size is
// exactly 84 + 50·count, else ASCII when it starts with "solid"; facet normals are ignored.
#include <string>
#include <vector>

#include "rhap/core/types.h"

namespace rhap::robot {

struct Triangle {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero(), c = Vec3::Zero();
};

// Throws rhap::Error naming the file: missing, empty, truncated, not STL, non-finite vertices.
std::vector<Triangle> read_stl(const std::string& path);
// The same from the file's bytes; `where` names them in errors.
std::vector<Triangle> parse_stl(const std::string& bytes, const std::string& where);
// Writes a binary STL (normals from the vertex order). Throws rhap::Error when it cannot.
void write_stl(const std::string& path, const std::vector<Triangle>& triangles);
// The 12 triangles of an axis-aligned box centred at the origin (outward-facing), for tests.
std::vector<Triangle> box_triangles(const Vec3& size_m);

}  // namespace rhap::robot

#include "rhap/io/foxglove_schemas.h"

#include <map>
#include <nlohmann/json.hpp>
#include <utility>

#include "rhap/core/error.h"

namespace rhap::io {
namespace {

using json = nlohmann::json;

json type(const char* t) { return {{"type", t}}; }
json number() { return type("number"); }
json integer() { return type("integer"); }
json string() { return type("string"); }
json boolean() { return type("boolean"); }
json bytes() { return {{"type", "string"}, {"contentEncoding", "base64"}}; }
json array(json items) { return {{"type", "array"}, {"items", std::move(items)}}; }
json object(const char* title, json properties) {
  return {{"title", title}, {"type", "object"}, {"properties", std::move(properties)}};
}
// An enumeration: its values by name.
json enumeration(const char* title, const std::vector<std::pair<const char*, int>>& values) {
  json one_of = json::array();
  for (const auto& [name, v] : values) one_of.push_back({{"title", name}, {"const", v}});
  return {{"title", title}, {"oneOf", one_of}};
}

json time_of(const char* title) { return object(title, {{"sec", integer()}, {"nsec", integer()}}); }
json vector3(const char* title = "foxglove.Vector3") {
  return object(title, {{"x", number()}, {"y", number()}, {"z", number()}});
}
json quaternion() {
  return object("foxglove.Quaternion",
                {{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}});
}
json pose() {
  return object("foxglove.Pose", {{"position", vector3()}, {"orientation", quaternion()}});
}
json color() {
  return object("foxglove.Color",
                {{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}});
}
json point3() { return vector3("foxglove.Point3"); }

json scene_entity() {
  const json arrow = object("foxglove.ArrowPrimitive", {{"pose", pose()},
                                                        {"shaft_length", number()},
                                                        {"shaft_diameter", number()},
                                                        {"head_length", number()},
                                                        {"head_diameter", number()},
                                                        {"color", color()}});
  const json cube =
      object("foxglove.CubePrimitive", {{"pose", pose()}, {"size", vector3()}, {"color", color()}});
  const json sphere = object("foxglove.SpherePrimitive",
                             {{"pose", pose()}, {"size", vector3()}, {"color", color()}});
  const json cylinder = object("foxglove.CylinderPrimitive", {{"pose", pose()},
                                                              {"size", vector3()},
                                                              {"bottom_scale", number()},
                                                              {"top_scale", number()},
                                                              {"color", color()}});
  const json line = object(
      "foxglove.LinePrimitive",
      {{"type",
        enumeration("foxglove.LineType", {{"LINE_STRIP", 0}, {"LINE_LOOP", 1}, {"LINE_LIST", 2}})},
       {"pose", pose()},
       {"thickness", number()},
       {"scale_invariant", boolean()},
       {"points", array(point3())},
       {"color", color()},
       {"colors", array(color())},
       {"indices", array(integer())}});
  const json triangles = object("foxglove.TriangleListPrimitive", {{"pose", pose()},
                                                                   {"points", array(point3())},
                                                                   {"color", color()},
                                                                   {"colors", array(color())},
                                                                   {"indices", array(integer())}});
  const json text = object("foxglove.TextPrimitive", {{"pose", pose()},
                                                      {"billboard", boolean()},
                                                      {"font_size", number()},
                                                      {"scale_invariant", boolean()},
                                                      {"color", color()},
                                                      {"text", string()}});
  const json model = object("foxglove.ModelPrimitive", {{"pose", pose()},
                                                        {"scale", vector3()},
                                                        {"color", color()},
                                                        {"override_color", boolean()},
                                                        {"url", string()},
                                                        {"media_type", string()},
                                                        {"data", bytes()}});
  return object("foxglove.SceneEntity",
                {{"timestamp", time_of("time")},
                 {"frame_id", string()},
                 {"id", string()},
                 {"lifetime", time_of("duration")},
                 {"frame_locked", boolean()},
                 {"metadata",
                  array(object("foxglove.KeyValuePair", {{"key", string()}, {"value", string()}}))},
                 {"arrows", array(arrow)},
                 {"cubes", array(cube)},
                 {"spheres", array(sphere)},
                 {"cylinders", array(cylinder)},
                 {"lines", array(line)},
                 {"triangles", array(triangles)},
                 {"texts", array(text)},
                 {"models", array(model)}});
}

json scene_update() {
  const json deletion = object(
      "foxglove.SceneEntityDeletion",
      {{"timestamp", time_of("time")},
       {"type", enumeration("foxglove.SceneEntityDeletionType", {{"MATCHING_ID", 0}, {"ALL", 1}})},
       {"id", string()}});
  return object("foxglove.SceneUpdate",
                {{"deletions", array(deletion)}, {"entities", array(scene_entity())}});
}

json grid() {
  const json field = object("foxglove.PackedElementField",
                            {{"name", string()},
                             {"offset", integer()},
                             {"type", enumeration("foxglove.NumericType", {{"UNKNOWN", 0},
                                                                           {"UINT8", 1},
                                                                           {"INT8", 2},
                                                                           {"UINT16", 3},
                                                                           {"INT16", 4},
                                                                           {"UINT32", 5},
                                                                           {"INT32", 6},
                                                                           {"FLOAT32", 7},
                                                                           {"FLOAT64", 8}})}});
  return object("foxglove.Grid",
                {{"timestamp", time_of("time")},
                 {"frame_id", string()},
                 {"pose", pose()},
                 {"column_count", integer()},
                 {"cell_size", object("foxglove.Vector2", {{"x", number()}, {"y", number()}})},
                 {"row_stride", integer()},
                 {"cell_stride", integer()},
                 {"fields", array(field)},
                 {"data", bytes()}});
}

json poses_in_frame() {
  return object("foxglove.PosesInFrame",
                {{"timestamp", time_of("time")}, {"frame_id", string()}, {"poses", array(pose())}});
}

json frame_transforms() {
  const json transform = object("foxglove.FrameTransform", {{"timestamp", time_of("time")},
                                                            {"parent_frame_id", string()},
                                                            {"child_frame_id", string()},
                                                            {"translation", vector3()},
                                                            {"rotation", quaternion()}});
  return object("foxglove.FrameTransforms", {{"transforms", array(transform)}});
}

json raw_image() {
  return object("foxglove.RawImage", {{"timestamp", time_of("time")},
                                      {"frame_id", string()},
                                      {"width", integer()},
                                      {"height", integer()},
                                      {"encoding", string()},
                                      {"step", integer()},
                                      {"data", bytes()}});
}

json log() {
  return object("foxglove.Log", {{"timestamp", time_of("time")},
                                 {"level", enumeration("foxglove.LogLevel", {{"UNKNOWN", 0},
                                                                             {"DEBUG", 1},
                                                                             {"INFO", 2},
                                                                             {"WARNING", 3},
                                                                             {"ERROR", 4},
                                                                             {"FATAL", 5}})},
                                 {"message", string()},
                                 {"name", string()},
                                 {"file", string()},
                                 {"line", integer()}});
}

const std::map<std::string, std::string>& schemas() {
  static const std::map<std::string, std::string> all = {
      {"foxglove.SceneUpdate", scene_update().dump()},
      {"foxglove.Grid", grid().dump()},
      {"foxglove.PosesInFrame", poses_in_frame().dump()},
      {"foxglove.FrameTransforms", frame_transforms().dump()},
      {"foxglove.RawImage", raw_image().dump()},
      {"foxglove.Log", log().dump()}};
  return all;
}

}  // namespace

const std::vector<std::string>& foxglove_schema_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, text] : schemas()) n.push_back(name);
    return n;
  }();
  return names;
}

const std::string& foxglove_schema(const std::string& name) {
  const auto it = schemas().find(name);
  std::string known;
  for (const std::string& n : foxglove_schema_names()) known += (known.empty() ? "" : ", ") + n;
  check(it != schemas().end(), "foxglove schema",
        "'" + name + "' is not one rhap writes (" + known + ")");
  return it->second;
}

}  // namespace rhap::io

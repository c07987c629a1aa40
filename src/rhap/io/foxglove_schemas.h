#pragma once
// The JSON Schemas (schema encoding "jsonschema") of the Foxglove message types rhap writes to
// MCAP files with message encoding "json": every property of each type with its JSON type, the
// titles Foxglove gives nested types ("foxglove.Pose", "time", …), the enumerations' values and
// "contentEncoding": "base64" on bytes fields (Foxglove decodes those). Written from the
// @foxglove/schemas package's definitions (MIT), without their descriptions; the tests compare
// each with that package property by property (tests/mcap/check_mcap.js).
#include <string>
#include <vector>

namespace rhap::io {

// "foxglove.SceneUpdate", "foxglove.Grid", "foxglove.PosesInFrame", "foxglove.FrameTransforms",
// "foxglove.RawImage", "foxglove.Log".
const std::vector<std::string>& foxglove_schema_names();
// The schema text of one of those names; rhap::Error for any other name.
const std::string& foxglove_schema(const std::string& name);

}  // namespace rhap::io

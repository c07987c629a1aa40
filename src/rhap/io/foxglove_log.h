#pragma once
// An MCAP file of Foxglove messages in JSON (what Foxglove opens): one channel per topic,
// message encoding "json", its Foxglove schema (foxglove_schemas.h, encoding "jsonschema") added
// once on first use; a message's log and publish time are the time given.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "rhap/io/mcap_writer.h"

namespace rhap::io {

class FoxgloveLog {
 public:
  explicit FoxgloveLog(const std::string& path, McapWriterParams params = {});

  // rhap::Error for a schema rhap has no text for, a topic used before with another schema or a
  // negative time.
  void publish(const std::string& topic, const std::string& schema, double t_s,
               const nlohmann::json& message);
  // Writes the summary and closes the file (see McapWriter::close).
  void close() { writer_.close(); }
  const McapWriter& writer() const { return writer_; }

 private:
  McapWriter writer_;
  std::map<std::string, uint16_t> schema_ids_;                        // by schema name
  std::map<std::string, std::pair<uint16_t, std::string>> channels_;  // topic → (id, schema)
};

}  // namespace rhap::io

#include "rhap/io/foxglove_log.h"

#include "rhap/core/error.h"
#include "rhap/io/foxglove_messages.h"
#include "rhap/io/foxglove_schemas.h"

namespace rhap::io {

FoxgloveLog::FoxgloveLog(const std::string& path, McapWriterParams params)
    : writer_(path, std::move(params)) {}

void FoxgloveLog::publish(const std::string& topic, const std::string& schema, double t_s,
                          const nlohmann::json& message) {
  auto ch = channels_.find(topic);
  if (ch == channels_.end()) {
    auto s = schema_ids_.find(schema);
    if (s == schema_ids_.end())
      s = schema_ids_
              .emplace(schema, writer_.add_schema(schema, "jsonschema", foxglove_schema(schema)))
              .first;
    ch = channels_
             .emplace(topic, std::make_pair(writer_.add_channel(topic, "json", s->second), schema))
             .first;
  }
  check(ch->second.second == schema, writer_.path(),
        "topic '" + topic + "' carries " + ch->second.second + ", not " + schema);
  const uint64_t ns = foxglove::to_nanoseconds(t_s);
  writer_.write_message(ch->second.first, ns, ns, message.dump());
}

}  // namespace rhap::io

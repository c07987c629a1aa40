#pragma once
// A minimal MCAP reader for the tests, written from the specification (https://mcap.dev/spec):
// it reads a whole file and checks, with gtest EXPECTs, every offset, length and CRC the format
// defines — magic, Header, chunks (CRC of the uncompressed records, start/end times), message
// indexes (each entry points at a Message of its channel and time), DataEnd CRC, summary groups
// and summary offsets, statistics, chunk indexes (offsets of the chunk and of its message
// indexes, sizes) and the Footer CRC. zstd chunks are decompressed with libzstd.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rhap::test {

struct McapMessage {
  uint16_t channel = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0, publish_time = 0;
  std::string data;
};

struct McapChannel {
  uint16_t schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};

struct McapSchema {
  std::string name, encoding, data;
};

// Everything the reader learnt from a file.
struct McapContents {
  std::vector<McapMessage> messages;  // in file order, from inside chunks
  std::map<uint16_t, McapSchema> schemas;
  std::map<uint16_t, McapChannel> channels;
  uint64_t chunks = 0, message_indexes = 0, chunk_indexes = 0;
  uint64_t stats_messages = 0, stats_chunks = 0;
  std::map<uint16_t, uint64_t> stats_per_channel;
  std::string profile, library;
};

// Reads `path`, checking its structure (EXPECT failures name what is wrong).
McapContents read_mcap(const std::string& path);

}  // namespace rhap::test

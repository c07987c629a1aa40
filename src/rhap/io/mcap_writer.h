#pragma once
// MCAP files (https://mcap.dev/spec, major version 0): timestamped messages on channels, each
// channel with an optional schema, as Foxglove and the MCAP tools read them. All integers are
// little-endian; a String is a uint32 byte count and UTF-8 bytes, Bytes a uint32 count and the
// bytes, a Map or an Array a uint32 byte count of its serialized entries. A file is
//   magic "\x89MCAP0\r\n", Header, data section, summary section, summary offset section,
//   Footer, magic,
// every section a sequence of records <opcode u8><content length u64><content>. This writer puts
// Schema, Channel and Message records into Chunks (content: start/end log time of its messages,
// uncompressed size, CRC-32 of the uncompressed records, compression, the records), each Chunk
// followed by one MessageIndex per channel in it ((log time, offset within the uncompressed
// records) per message); DataEnd carries the CRC-32 of every byte before it. The summary repeats
// every Schema and Channel and adds Statistics and one ChunkIndex per chunk (its file offset and
// length, the file offset of each of its MessageIndex records, sizes, compression); one
// SummaryOffset per record kind there points at its group; the Footer holds the summary's and the
// summary offsets' file offsets and the CRC-32 from the summary's first byte to the Footer's
// summary offset field. Readers can thus seek to any message by time without reading the rest.
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "rhap/io/crc32.h"

namespace rhap::io {

struct McapWriterParams {
  // Chunk compression: "zstd" (libzstd) or "" (records stored as they are).
  std::string compression = "zstd";
  int zstd_level = 3;  // 1 (fastest) … 19 (smallest)
  // A chunk is written once its uncompressed records reach this size; a larger message makes a
  // chunk of its own.
  uint64_t chunk_size_bytes = 1u << 20;
  std::string profile;           // the Header's profile ("": none; "ros1", "ros2" are others')
  std::string library = "rhap";  // the Header's library (who wrote the file)
  // Throws rhap::Error naming the field.
  void validate() const;
};

// Writes one MCAP file. Schemas, channels and messages may be added in any order (a channel's
// schema first); close() writes the summary. rhap::Error on bad ids, a closed writer or a failed
// write, naming the file.
class McapWriter {
 public:
  // Writes the magic and the Header to a temporary file beside `path`; close() renames it onto
  // `path`, so a failed or interrupted run leaves no truncated file (an existing one stays).
  explicit McapWriter(const std::string& path, McapWriterParams params = {});
  // Closes a file not closed yet (errors are lost then: call close()); while an exception
  // unwinds the stack the file is dropped instead: a failed run leaves no file.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // The new schema's id (1, 2, …); e.g. name "foxglove.Grid", encoding "jsonschema".
  uint16_t add_schema(const std::string& name, const std::string& encoding, std::string_view data);
  // The new channel's id (0, 1, …); schema_id 0: the channel has no schema.
  uint16_t add_channel(const std::string& topic, const std::string& message_encoding,
                       uint16_t schema_id, const std::map<std::string, std::string>& metadata = {});
  // One message on a channel; sequence numbers count from 0 per channel. Times in nanoseconds.
  void write_message(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns,
                     std::string_view data);
  // Writes the open chunk, DataEnd, the summary, the summary offsets, the Footer and the magic.
  void close();

  const std::string& path() const { return path_; }
  uint64_t message_count() const { return message_count_; }
  uint64_t chunk_count() const { return chunk_indexes_.size(); }
  bool closed() const { return closed_; }

 private:
  struct ChunkIndex {
    uint64_t start_ns = 0, end_ns = 0, offset = 0, length = 0;
    std::map<uint16_t, uint64_t> message_index_offsets;
    uint64_t message_index_length = 0, compressed_size = 0, uncompressed_size = 0;
  };
  void check_open(const char* what) const;
  void emit(std::string_view bytes);
  void emit_record(uint8_t opcode, std::string_view content);
  void flush_chunk();
  void finish();             // close() but for the checks and the clean-up
  uint64_t write_summary();  // returns the summary offset section's file offset

  std::string path_;
  std::string temp_path_;  // written here, renamed onto path_ by close()
  int uncaught_ = 0;       // std::uncaught_exceptions() at construction
  McapWriterParams params_;
  std::ofstream out_;
  uint64_t offset_ = 0;  // bytes written so far
  Crc32 data_crc_, summary_crc_;
  Crc32* crc_ = &data_crc_;  // which CRC the bytes being written count towards
  bool closed_ = false;

  std::vector<std::string> schemas_;   // Schema record contents, id − 1
  std::vector<std::string> channels_;  // Channel record contents, by id
  std::vector<uint32_t> sequence_;     // next sequence number per channel
  std::vector<uint64_t> channel_messages_;
  uint64_t message_count_ = 0, start_ns_ = UINT64_MAX, end_ns_ = 0;

  // The open chunk: its records, the times of its messages, its message index per channel.
  std::string chunk_;
  uint64_t chunk_start_ns_ = UINT64_MAX, chunk_end_ns_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;
  std::vector<ChunkIndex> chunk_indexes_;
};

}  // namespace rhap::io

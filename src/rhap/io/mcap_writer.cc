#include "rhap/io/mcap_writer.h"

#include <zstd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>

#include "rhap/core/error.h"
#include "rhap/io/output_files.h"

namespace rhap::io {
namespace {

// Record opcodes (the specification's numbering).
constexpr uint8_t kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05,
                  kChunk = 0x06, kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B,
                  kSummaryOffset = 0x0E, kDataEnd = 0x0F;
constexpr std::string_view kMagic("\x89MCAP0\r\n", 8);

// Little-endian serialization into a record's content.
class Bytes {
 public:
  Bytes& u8(uint8_t v) { return raw(&v, 1); }
  Bytes& u16(uint16_t v) { return le(v, 2); }
  Bytes& u32(uint32_t v) { return le(v, 4); }
  Bytes& u64(uint64_t v) { return le(v, 8); }
  // String and Bytes: a uint32 length prefix.
  Bytes& str(std::string_view s, const std::string& where) {
    check(s.size() <= std::numeric_limits<uint32_t>::max(), where, "longer than 4 GiB");
    u32(static_cast<uint32_t>(s.size()));
    return raw(s.data(), s.size());
  }
  // Map and Array: a uint32 byte count of the entries that follow.
  Bytes& prefixed(const Bytes& entries, const std::string& where) { return str(entries.s, where); }
  Bytes& raw(const void* p, size_t n) {
    s.append(static_cast<const char*>(p), n);
    return *this;
  }
  std::string s;

 private:
  Bytes& le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
    return *this;
  }
};

// A record as bytes: <opcode><content length u64><content>.
std::string record(uint8_t opcode, std::string_view content) {
  Bytes b;
  b.u8(opcode).u64(content.size()).raw(content.data(), content.size());
  return std::move(b.s);
}

std::string zstd_compress(const std::string& in, int level, const std::string& where) {
  std::string out(ZSTD_compressBound(in.size()), '\0');
  const size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), level);
  check(!ZSTD_isError(n), where, std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

}  // namespace

void McapWriterParams::validate() const {
  check(compression.empty() || compression == "zstd", "mcap writer params",
        "compression = \"" + compression + "\" must be \"zstd\" or \"\" (none)");
  check(zstd_level >= 1 && zstd_level <= ZSTD_maxCLevel(), "mcap writer params",
        "zstd_level = " + std::to_string(zstd_level) + " must be in [1, " +
            std::to_string(ZSTD_maxCLevel()) + "]");
  check(chunk_size_bytes >= 1, "mcap writer params", "chunk_size_bytes must be >= 1");
}

McapWriter::McapWriter(const std::string& path, McapWriterParams params)
    : path_(path), params_(std::move(params)) {
  params_.validate();
  uncaught_ = std::uncaught_exceptions();
  {
    OutputFiles probe;  // checks the folder and picks the temporary name
    temp_path_ = probe.add(path);
  }
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  check(out_.good(), path, "cannot open for writing");
  emit(kMagic);
  Bytes header;
  header.str(params_.profile, path_).str(params_.library, path_);
  emit_record(kHeader, header.s);
}

McapWriter::~McapWriter() {
  if (closed_) return;
  if (std::uncaught_exceptions() > uncaught_) {  // a failed run: no file
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
    return;
  }
  try {
    close();
  } catch (...) {  // a destructor must not throw; callers who care call close()
  }
}

void McapWriter::check_open(const char* what) const {
  check(!closed_, path_, std::string(what) + " after close()");
}

void McapWriter::emit(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  check(out_.good(), path_, "write failed");
  crc_->update(bytes);
  offset_ += bytes.size();
}

void McapWriter::emit_record(uint8_t opcode, std::string_view content) {
  emit(record(opcode, content));
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                std::string_view data) {
  check_open("add_schema");
  check(!name.empty(), path_, "a schema needs a name");
  check(schemas_.size() < std::numeric_limits<uint16_t>::max(), path_, "more than 65535 schemas");
  const uint16_t id = static_cast<uint16_t>(schemas_.size() + 1);
  Bytes b;
  b.u16(id).str(name, path_).str(encoding, path_).str(data, path_);
  schemas_.push_back(b.s);
  chunk_ += record(kSchema, b.s);
  return id;
}

uint16_t McapWriter::add_channel(const std::string& topic, const std::string& message_encoding,
                                 uint16_t schema_id,
                                 const std::map<std::string, std::string>& metadata) {
  check_open("add_channel");
  check(schema_id <= schemas_.size(), path_,
        "channel '" + topic + "': schema id " + std::to_string(schema_id) + " was never added (" +
            std::to_string(schemas_.size()) + " schemas)");
  check(channels_.size() <= std::numeric_limits<uint16_t>::max(), path_,
        "more than 65536 channels");
  const uint16_t id = static_cast<uint16_t>(channels_.size());
  Bytes meta;
  for (const auto& [k, v] : metadata) meta.str(k, path_).str(v, path_);
  Bytes b;
  b.u16(id).u16(schema_id).str(topic, path_).str(message_encoding, path_).prefixed(meta, path_);
  channels_.push_back(b.s);
  sequence_.push_back(0);
  channel_messages_.push_back(0);
  chunk_ += record(kChannel, b.s);
  return id;
}

void McapWriter::write_message(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns,
                               std::string_view data) {
  check_open("write_message");
  check(channel_id < channels_.size(), path_,
        "message on channel " + std::to_string(channel_id) + ", which was never added (" +
            std::to_string(channels_.size()) + " channels)");
  Bytes b;
  b.u16(channel_id).u32(sequence_[channel_id]++).u64(log_time_ns).u64(publish_time_ns);
  b.raw(data.data(), data.size());
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  chunk_ += record(kMessage, b.s);
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  start_ns_ = std::min(start_ns_, log_time_ns);
  end_ns_ = std::max(end_ns_, log_time_ns);
  ++channel_messages_[channel_id];
  ++message_count_;
  if (chunk_.size() >= params_.chunk_size_bytes) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  const bool any = !chunk_index_.empty();
  ChunkIndex ix;
  ix.start_ns = any ? chunk_start_ns_ : 0;
  ix.end_ns = any ? chunk_end_ns_ : 0;
  ix.uncompressed_size = chunk_.size();
  const std::string stored =
      params_.compression == "zstd" ? zstd_compress(chunk_, params_.zstd_level, path_) : chunk_;
  ix.compressed_size = stored.size();
  Bytes b;
  b.u64(ix.start_ns).u64(ix.end_ns).u64(ix.uncompressed_size).u32(crc32(chunk_));
  b.str(params_.compression, path_).u64(stored.size()).raw(stored.data(), stored.size());
  ix.offset = offset_;
  emit_record(kChunk, b.s);
  ix.length = offset_ - ix.offset;
  const uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    Bytes list;
    for (const auto& [t, off] : entries) list.u64(t).u64(off);
    Bytes m;
    m.u16(channel).prefixed(list, path_);
    ix.message_index_offsets[channel] = offset_;
    emit_record(kMessageIndex, m.s);
  }
  ix.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(ix));
  chunk_.clear();
  chunk_index_.clear();
  chunk_start_ns_ = UINT64_MAX;
  chunk_end_ns_ = 0;
}

uint64_t McapWriter::write_summary() {
  // Groups of records of one kind, each pointed at by a SummaryOffset.
  struct Group {
    uint8_t opcode;
    uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](uint8_t opcode, const std::vector<std::string>& contents) {
    if (contents.empty()) return;
    const uint64_t start = offset_;
    for (const std::string& c : contents) emit_record(opcode, c);
    groups.push_back({opcode, start, offset_ - start});
  };
  group(kSchema, schemas_);
  group(kChannel, channels_);
  Bytes counts;
  for (size_t c = 0; c < channels_.size(); ++c)
    counts.u16(static_cast<uint16_t>(c)).u64(channel_messages_[c]);
  Bytes stats;
  stats.u64(message_count_)
      .u16(static_cast<uint16_t>(schemas_.size()))
      .u32(static_cast<uint32_t>(channels_.size()))
      .u32(0)  // attachments
      .u32(0)  // metadata records
      .u32(static_cast<uint32_t>(chunk_indexes_.size()))
      .u64(message_count_ ? start_ns_ : 0)
      .u64(message_count_ ? end_ns_ : 0)
      .prefixed(counts, path_);
  group(kStatistics, {stats.s});
  std::vector<std::string> chunk_indexes;
  for (const ChunkIndex& ix : chunk_indexes_) {
    Bytes offsets;
    for (const auto& [channel, off] : ix.message_index_offsets) offsets.u16(channel).u64(off);
    Bytes b;
    b.u64(ix.start_ns).u64(ix.end_ns).u64(ix.offset).u64(ix.length).prefixed(offsets, path_);
    b.u64(ix.message_index_length).str(params_.compression, path_);
    b.u64(ix.compressed_size).u64(ix.uncompressed_size);
    chunk_indexes.push_back(std::move(b.s));
  }
  group(kChunkIndex, chunk_indexes);
  const uint64_t summary_offset_start = offset_;
  for (const Group& g : groups) {
    Bytes b;
    b.u8(g.opcode).u64(g.start).u64(g.length);
    emit_record(kSummaryOffset, b.s);
  }
  return summary_offset_start;
}

void McapWriter::close() {
  check_open("close");
  closed_ = true;  // also when a write below fails: the file is not written twice
  try {
    finish();
  } catch (...) {  // a failed close leaves no file
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
    throw;
  }
}

void McapWriter::finish() {
  flush_chunk();
  Bytes data_end;
  data_end.u32(data_crc_.value());  // every byte from the leading magic to here
  emit_record(kDataEnd, data_end.s);
  const uint64_t summary_start = offset_;
  crc_ = &summary_crc_;
  const uint64_t summary_offset_start = write_summary();
  // The Footer: its CRC covers the summary, the summary offsets and the Footer up to and
  // including summary_offset_start.
  Bytes footer;
  footer.u8(kFooter).u64(8 + 8 + 4).u64(summary_start).u64(summary_offset_start);
  emit(footer.s);
  Bytes crc;
  crc.u32(summary_crc_.value());
  emit(crc.s);
  emit(kMagic);
  out_.close();
  std::error_code ec;
  if (out_.fail()) {
    std::filesystem::remove(temp_path_, ec);
    throw Error(path_ + ": write failed (closing the file)");
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    std::filesystem::remove(temp_path_, ec);
    throw Error(path_ + ": cannot rename the written file into place");
  }
}

}  // namespace rhap::io

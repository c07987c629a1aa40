#include "support/mcap_reader.h"

#include <gtest/gtest.h>
#include <zstd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string_view>

#include "rhap/io/crc32.h"

namespace rhap::test {
namespace {

struct Cursor {
  std::string_view s;
  size_t at = 0;
  uint64_t le(int n) {
    EXPECT_LE(at + n, s.size()) << "read past the end";
    uint64_t v = 0;
    for (int i = 0; i < n && at + i < s.size(); ++i)
      v |= static_cast<uint64_t>(static_cast<uint8_t>(s[at + i])) << (8 * i);
    at += n;
    return v;
  }
  uint8_t u8() { return static_cast<uint8_t>(le(1)); }
  uint16_t u16() { return static_cast<uint16_t>(le(2)); }
  uint32_t u32() { return static_cast<uint32_t>(le(4)); }
  uint64_t u64() { return le(8); }
  std::string_view bytes(size_t n) {
    EXPECT_LE(at + n, s.size());
    n = std::min(n, s.size() - std::min(at, s.size()));
    const std::string_view b = s.substr(std::min(at, s.size()), n);
    at += n;
    return b;
  }
  std::string str() { return std::string(bytes(u32())); }
  bool done() const { return at >= s.size(); }
};

struct Record {
  uint8_t opcode = 0;
  uint64_t offset = 0;  // of the opcode, from the start of the buffer it was read from
  uint64_t length = 0;  // whole record: 9 + content
  std::string_view content;
};

std::vector<Record> records(std::string_view buf, size_t from, size_t to) {
  std::vector<Record> out;
  Cursor c{buf, from};
  while (c.at < to && c.at < buf.size()) {
    Record r;
    r.offset = c.at;
    r.opcode = c.u8();
    const uint64_t n = c.u64();
    r.content = c.bytes(n);
    r.length = 9 + n;
    out.push_back(r);
  }
  EXPECT_EQ(c.at, to) << "records overrun their section";
  return out;
}

McapMessage parse_message(std::string_view content) {
  Cursor c{content};
  McapMessage m;
  m.channel = c.u16();
  m.sequence = c.u32();
  m.log_time = c.u64();
  m.publish_time = c.u64();
  m.data = std::string(content.substr(std::min(c.at, content.size())));
  return m;
}

McapSchema parse_schema(std::string_view content, uint16_t* id) {
  Cursor c{content};
  *id = c.u16();
  McapSchema s;
  s.name = c.str();
  s.encoding = c.str();
  s.data = c.str();
  EXPECT_TRUE(c.done());
  return s;
}

McapChannel parse_channel(std::string_view content, uint16_t* id) {
  Cursor c{content};
  *id = c.u16();
  McapChannel ch;
  ch.schema_id = c.u16();
  ch.topic = c.str();
  ch.message_encoding = c.str();
  const uint32_t n = c.u32();
  const size_t end = c.at + n;
  while (c.at < end) {
    std::string k = c.str();
    ch.metadata[k] = c.str();
  }
  EXPECT_TRUE(c.done());
  return ch;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string decompress(std::string_view compression, std::string_view stored, uint64_t size) {
  if (compression.empty()) return std::string(stored);
  EXPECT_EQ(compression, "zstd");
  std::string out(size, '\0');
  const size_t n = ZSTD_decompress(out.data(), out.size(), stored.data(), stored.size());
  EXPECT_FALSE(ZSTD_isError(n)) << ZSTD_getErrorName(n);
  EXPECT_EQ(n, size);
  return out;
}

// Checks a chunk index against the chunk and message indexes it points at.
void check_chunk_index(std::string_view content, const std::map<uint64_t, const Record*>& at) {
  Cursor c{content};
  const uint64_t start = c.u64(), end = c.u64(), chunk_at = c.u64(), chunk_len = c.u64();
  const auto chunk_it = at.find(chunk_at);
  EXPECT_TRUE(chunk_it != at.end()) << "chunk index points at offset " << chunk_at;
  if (chunk_it == at.end()) return;
  const Record& chunk = *chunk_it->second;
  EXPECT_EQ(chunk.opcode, 0x06);
  EXPECT_EQ(chunk.length, chunk_len);
  Cursor cc{chunk.content};
  EXPECT_EQ(cc.u64(), start);
  EXPECT_EQ(cc.u64(), end);
  const uint64_t size = cc.u64();
  cc.u32();
  const std::string compression = cc.str();
  const std::string_view stored = cc.bytes(cc.u64());
  const std::string inner = decompress(compression, stored, size);
  const uint32_t map_bytes = c.u32();
  uint64_t index_bytes = 0;
  for (uint32_t i = 0; i < map_bytes; i += 10) {
    const uint16_t ch = c.u16();
    const uint64_t mi_at = c.u64();
    const auto mi_it = at.find(mi_at);
    EXPECT_TRUE(mi_it != at.end()) << "message index offset " << mi_at;
    if (mi_it == at.end()) continue;
    const Record& mi = *mi_it->second;
    EXPECT_EQ(mi.opcode, 0x07);
    EXPECT_EQ(mi_at, chunk_at + chunk_len + index_bytes) << "message indexes follow their chunk";
    index_bytes += mi.length;
    Cursor mc{mi.content};
    EXPECT_EQ(mc.u16(), ch);
    const uint32_t n = mc.u32();
    EXPECT_EQ(n % 16, 0u);
    for (uint32_t k = 0; k < n; k += 16) {
      const uint64_t t = mc.u64(), off = mc.u64();
      // The offset is of a Message record of this channel and time in the chunk's records.
      ASSERT_LT(off + 9, inner.size() + 1);
      const uint64_t len = Cursor{inner, off + 1}.u64();
      const std::vector<Record> m = records(inner, off, off + 9 + len);
      ASSERT_EQ(m.size(), 1u);
      EXPECT_EQ(m[0].opcode, 0x05);
      const McapMessage msg = parse_message(m[0].content);
      EXPECT_EQ(msg.channel, ch);
      EXPECT_EQ(msg.log_time, t);
    }
    EXPECT_TRUE(mc.done());
  }
  EXPECT_EQ(c.u64(), index_bytes) << "message_index_length";
  EXPECT_EQ(c.str(), compression);
  EXPECT_EQ(c.u64(), stored.size());
  EXPECT_EQ(c.u64(), size);
  EXPECT_TRUE(c.done());
}

// One chunk: the CRC of its decompressed records, each schema before its channels and each
// channel before its messages, and its message time range.
void read_chunk(std::string_view content, McapContents* rb, std::map<uint16_t, McapSchema>* schemas,
                std::map<uint16_t, McapChannel>* channels) {
  Cursor c{content};
  const uint64_t start = c.u64(), end = c.u64(), size = c.u64();
  const uint32_t crc = c.u32();
  const std::string compression = c.str();
  const std::string inner = decompress(compression, c.bytes(c.u64()), size);
  EXPECT_TRUE(c.done());
  EXPECT_EQ(crc, io::crc32(inner)) << "chunk CRC of the uncompressed records";
  uint64_t lo = UINT64_MAX, hi = 0;
  for (const Record& ir : records(inner, 0, inner.size())) {
    uint16_t id = 0;
    if (ir.opcode == 0x03) {
      const McapSchema schema = parse_schema(ir.content, &id);
      (*schemas)[id] = schema;
    } else if (ir.opcode == 0x04) {
      McapChannel ch = parse_channel(ir.content, &id);
      EXPECT_TRUE(ch.schema_id == 0 || schemas->count(ch.schema_id))
          << "channel " << ch.topic << " before its schema";
      (*channels)[id] = ch;
    } else if (ir.opcode == 0x05) {
      rb->messages.push_back(parse_message(ir.content));
      EXPECT_TRUE(channels->count(rb->messages.back().channel)) << "message before channel";
      lo = std::min(lo, rb->messages.back().log_time);
      hi = std::max(hi, rb->messages.back().log_time);
    } else {
      ADD_FAILURE() << "opcode " << int(ir.opcode) << " inside a chunk";
    }
  }
  if (lo != UINT64_MAX) {
    EXPECT_EQ(start, lo) << "chunk message_start_time";
    EXPECT_EQ(end, hi) << "chunk message_end_time";
  }
}

// The Statistics record, against the schemas and channels the chunks held.
void read_statistics(std::string_view content, size_t schemas, size_t channels, McapContents* rb) {
  Cursor c{content};
  rb->stats_messages = c.u64();
  EXPECT_EQ(c.u16(), schemas);
  EXPECT_EQ(c.u32(), channels);
  EXPECT_EQ(c.u32(), 0u);  // attachments
  EXPECT_EQ(c.u32(), 0u);  // metadata
  rb->stats_chunks = c.u32();
  c.u64();
  c.u64();
  const uint32_t n = c.u32();
  for (uint32_t i = 0; i < n; i += 10) {
    const uint16_t ch = c.u16();
    rb->stats_per_channel[ch] = c.u64();
  }
  EXPECT_TRUE(c.done());
}

}  // namespace

McapContents read_mcap(const std::string& path) {
  const std::string f = read_bytes(path);
  const std::string_view magic("\x89MCAP0\r\n", 8);
  McapContents rb;
  EXPECT_GE(f.size(), 2 * magic.size() + 9 + 29) << path;
  if (f.size() < 2 * magic.size() + 38) return rb;
  EXPECT_EQ(std::string_view(f).substr(0, 8), magic);
  EXPECT_EQ(std::string_view(f).substr(f.size() - 8), magic);
  // Footer: the last record, 9 + 20 bytes before the closing magic.
  const size_t footer_at = f.size() - 8 - 29;
  Cursor fc{f, footer_at};
  EXPECT_EQ(fc.u8(), 0x02);
  EXPECT_EQ(fc.u64(), 20u);
  const uint64_t summary_start = fc.u64(), summary_offset_start = fc.u64();
  const uint32_t summary_crc = fc.u32();
  EXPECT_EQ(summary_crc, io::crc32(std::string_view(f).substr(
                             summary_start, footer_at + 1 + 8 + 16 - summary_start)))
      << "footer CRC: summary start through summary_offset_start";

  // The data section: Header, chunks each followed by its message indexes, DataEnd.
  const std::vector<Record> data = records(f, 8, summary_start);
  EXPECT_GE(data.size(), 2u);
  if (data.size() < 2) return rb;
  EXPECT_EQ(data.front().opcode, 0x01);
  Cursor hc{data.front().content};
  rb.profile = hc.str();
  rb.library = hc.str();
  EXPECT_EQ(data.back().opcode, 0x0F);
  EXPECT_EQ(Cursor{data.back().content}.u32(),
            io::crc32(std::string_view(f).substr(0, data.back().offset)))
      << "DataEnd CRC: every byte before it";
  std::map<uint64_t, const Record*> at;  // file offset → record
  for (const Record& r : data) at[r.offset] = &r;
  std::map<uint16_t, McapSchema> chunk_schemas;
  std::map<uint16_t, McapChannel> chunk_channels;
  for (const Record& r : data) {
    if (r.opcode == 0x07) ++rb.message_indexes;
    if (r.opcode != 0x06) continue;
    ++rb.chunks;
    read_chunk(r.content, &rb, &chunk_schemas, &chunk_channels);
  }

  // The summary: grouped records, each group pointed at by a SummaryOffset.
  const std::vector<Record> summary = records(f, summary_start, summary_offset_start);
  const std::vector<Record> offsets = records(f, summary_offset_start, footer_at);
  size_t covered = 0;
  for (const Record& so : offsets) {
    EXPECT_EQ(so.opcode, 0x0E);
    Cursor c{so.content};
    const uint8_t op = c.u8();
    const uint64_t start = c.u64(), length = c.u64();
    for (const Record& r : records(f, start, start + length)) {
      EXPECT_EQ(r.opcode, op) << "a summary offset group holds one record kind";
      ++covered;
    }
  }
  EXPECT_EQ(covered, summary.size()) << "summary offsets cover the whole summary";
  for (const Record& r : summary) {
    uint16_t id = 0;
    if (r.opcode == 0x03) {
      const McapSchema s = parse_schema(r.content, &id);
      rb.schemas[id] = s;
    } else if (r.opcode == 0x04) {
      const McapChannel ch = parse_channel(r.content, &id);
      rb.channels[id] = ch;
    } else if (r.opcode == 0x0B) {
      read_statistics(r.content, chunk_schemas.size(), chunk_channels.size(), &rb);
    } else if (r.opcode == 0x08) {
      ++rb.chunk_indexes;
      check_chunk_index(r.content, at);
    } else {
      ADD_FAILURE() << "unexpected opcode " << int(r.opcode) << " in the summary";
    }
  }
  // The summary repeats the schemas and channels the chunks hold.
  EXPECT_EQ(rb.schemas.size(), chunk_schemas.size());
  for (const auto& [id, s] : chunk_schemas) {
    EXPECT_EQ(rb.schemas[id].name, s.name);
    EXPECT_EQ(rb.schemas[id].data, s.data);
  }
  EXPECT_EQ(rb.channels.size(), chunk_channels.size());
  for (const auto& [id, ch] : chunk_channels) {
    EXPECT_EQ(rb.channels[id].topic, ch.topic);
    EXPECT_EQ(rb.channels[id].schema_id, ch.schema_id);
    EXPECT_EQ(rb.channels[id].metadata, ch.metadata);
  }
  EXPECT_EQ(rb.chunk_indexes, rb.chunks);
  return rb;
}

}  // namespace rhap::test

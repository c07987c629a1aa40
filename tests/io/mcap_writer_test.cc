// Tests for rhap::io::McapWriter and CRC-32: known CRC vectors; files read back by the tests' MCAP
// reader (support/mcap_reader.h: records, chunks and their CRCs, message indexes, chunk indexes,
// statistics, summary offsets, footer CRC), uncompressed and zstd, one and many chunks; errors.
#include "rhap/io/mcap_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "rhap/core/error.h"
#include "rhap/io/crc32.h"
#include "support/error_text.h"
#include "support/mcap_reader.h"
#include "support/temp_dir.h"

namespace rhap::io {
namespace {

namespace fs = std::filesystem;
using test::McapContents;
using test::McapMessage;
using test::read_mcap;

class McapWriterTest : public test::TempDirTest {
 public:
 protected:
};

TEST(Crc32, KnownVectors) {
  EXPECT_EQ(crc32(""), 0x00000000u);
  EXPECT_EQ(crc32("a"), 0xE8B7BE43u);
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339u);
  Crc32 c;  // pieces give the CRC of the whole
  c.update("12345");
  c.update("6789");
  EXPECT_EQ(c.value(), 0xCBF43926u);
}

// Writes three channels (one without a schema) across several chunks.
void write_sample(const std::string& file, const McapWriterParams& p, int messages) {
  McapWriter w(file, p);
  const uint16_t s1 = w.add_schema("test.A", "jsonschema", "{\"type\":\"object\"}");
  const uint16_t c0 = w.add_channel("/a", "json", s1, {{"k", "v"}});
  const uint16_t c1 = w.add_channel("/b", "json", s1);
  const uint16_t s2 = w.add_schema("test.B", "jsonschema", "{}");
  const uint16_t c2 = w.add_channel("/raw", "application/octet-stream", 0);
  EXPECT_EQ(s1, 1);
  EXPECT_EQ(s2, 2);
  EXPECT_EQ(c0, 0);
  EXPECT_EQ(c2, 2);
  for (int i = 0; i < messages; ++i) {
    const uint16_t ch = i % 3 == 0 ? c0 : i % 3 == 1 ? c1 : c2;
    // Times not in order within a chunk: chunk start/end are min/max.
    const uint64_t t = 1000000ull * static_cast<uint64_t>(i) + (i % 2 ? 500 : 0);
    w.write_message(ch, t, t + 1, "{\"i\":" + std::to_string(i) + "}");
  }
  w.close();
}

TEST_F(McapWriterTest, UncompressedRoundTripWithManyChunks) {
  McapWriterParams p;
  p.compression = "";
  p.chunk_size_bytes = 200;  // several messages per chunk, many chunks
  p.profile = "";
  p.library = "rhap test";
  write_sample(path("a.mcap"), p, 50);
  const McapContents rb = read_mcap(path("a.mcap"));
  EXPECT_EQ(rb.library, "rhap test");
  ASSERT_EQ(rb.messages.size(), 50u);
  EXPECT_GT(rb.chunks, 5u);
  EXPECT_EQ(rb.stats_chunks, rb.chunks);
  EXPECT_EQ(rb.stats_messages, 50u);
  EXPECT_EQ(rb.stats_per_channel.at(0), 17u);
  EXPECT_EQ(rb.stats_per_channel.at(1), 17u);
  EXPECT_EQ(rb.stats_per_channel.at(2), 16u);
  EXPECT_EQ(rb.schemas.at(1).name, "test.A");
  EXPECT_EQ(rb.schemas.at(1).encoding, "jsonschema");
  EXPECT_EQ(rb.schemas.at(1).data, "{\"type\":\"object\"}");
  EXPECT_EQ(rb.schemas.at(2).name, "test.B");
  EXPECT_EQ(rb.channels.at(2).topic, "/raw");
  EXPECT_EQ(rb.channels.at(2).schema_id, 0);
  EXPECT_EQ(rb.channels.at(0).message_encoding, "json");
  EXPECT_EQ(rb.channels.at(0).metadata, (std::map<std::string, std::string>{{"k", "v"}}));
  std::map<uint16_t, uint32_t> next;
  for (int i = 0; i < 50; ++i) {
    const McapMessage& m = rb.messages[i];
    EXPECT_EQ(m.data, "{\"i\":" + std::to_string(i) + "}");
    EXPECT_EQ(m.sequence, next[m.channel]++) << "sequence numbers count per channel";
    EXPECT_EQ(m.publish_time, m.log_time + 1);
  }
}

TEST_F(McapWriterTest, ZstdRoundTrip) {
  McapWriterParams p;  // zstd, 1 MiB chunks: one chunk
  write_sample(path("z.mcap"), p, 300);
  const McapContents rb = read_mcap(path("z.mcap"));
  ASSERT_EQ(rb.messages.size(), 300u);
  EXPECT_EQ(rb.chunks, 1u);
  EXPECT_EQ(rb.message_indexes, 3u);
  p.chunk_size_bytes = 1000;
  write_sample(path("z2.mcap"), p, 300);
  const McapContents rb2 = read_mcap(path("z2.mcap"));
  ASSERT_EQ(rb2.messages.size(), 300u);
  EXPECT_GT(rb2.chunks, 3u);
  // zstd actually compresses these repetitive records.
  EXPECT_LT(fs::file_size(path("z.mcap")), fs::file_size(path("z2.mcap")));
}

TEST_F(McapWriterTest, EmptyFileAndLargeMessage) {
  {
    McapWriter w(path("empty.mcap"));
    w.close();
  }
  const McapContents e = read_mcap(path("empty.mcap"));
  EXPECT_EQ(e.messages.size(), 0u);
  EXPECT_EQ(e.chunks, 0u);
  {
    McapWriterParams p;
    p.chunk_size_bytes = 64;
    McapWriter w(path("big.mcap"), p);
    const uint16_t c = w.add_channel("/big", "raw", 0);
    w.write_message(c, 5, 5, std::string(100000, 'x'));  // larger than a chunk: a chunk of its own
    w.write_message(c, 6, 6, "y");
    // The destructor closes a file not closed.
  }
  const McapContents b = read_mcap(path("big.mcap"));
  ASSERT_EQ(b.messages.size(), 2u);
  EXPECT_EQ(b.messages[0].data.size(), 100000u);
  EXPECT_EQ(b.chunks, 2u);
}

TEST_F(McapWriterTest, Errors) {
  EXPECT_ERROR_HAS(McapWriter("/no/such/folder/x.mcap"), "/no/such/folder/x.mcap: cannot open");
  McapWriterParams bad;
  bad.compression = "lz5";
  EXPECT_ERROR_HAS(McapWriter(path("x.mcap"), bad), "compression = \"lz5\"");
  bad = {};
  bad.zstd_level = 0;
  EXPECT_ERROR_HAS(bad.validate(), "zstd_level = 0");
  bad = {};
  bad.chunk_size_bytes = 0;
  EXPECT_ERROR_HAS(bad.validate(), "chunk_size_bytes");
  McapWriter w(path("e.mcap"));
  EXPECT_ERROR_HAS(w.add_channel("/a", "json", 3), "schema id 3 was never added");
  EXPECT_ERROR_HAS(w.write_message(0, 0, 0, "x"), "channel 0, which was never added");
  w.close();
  EXPECT_ERROR_HAS(w.add_schema("s", "e", ""), "add_schema after close()");
  EXPECT_ERROR_HAS(w.close(), "close after close()");
}

}  // namespace
}  // namespace rhap::io

#include "rhap/io/output_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rhap/core/error.h"
#include "rhap/io/mcap_writer.h"
#include "rhap/io/npy.h"
#include "rhap/io/ros_map.h"
#include "support/error_text.h"
#include "support/temp_dir.h"

namespace rhap::io {
namespace {

namespace fs = std::filesystem;

class OutputFilesTest : public test::TempDirTest {
 protected:
  // Every name in the folder, sorted: what a failed command must not leave behind.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  static void put(const std::string& path, const std::string& text) {
    std::ofstream f(path);
    f << text;
  }
  static std::string get(const std::string& path) {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
};

TEST_F(OutputFilesTest, CommitRenamesEveryFileIntoPlace) {
  {
    OutputFiles out;
    const std::string a = out.add(path("a.csv")), b = out.add(path("b.txt"));
    EXPECT_NE(a, path("a.csv"));
    EXPECT_EQ(fs::path(a).parent_path(), dir_);  // beside the target: the rename is atomic
    put(a, "one");
    put(b, "two");
    EXPECT_EQ(listing().size(), 2u);
    EXPECT_FALSE(fs::exists(path("a.csv")));  // not before commit()
    out.commit();
    EXPECT_TRUE(out.committed());
  }
  EXPECT_EQ(listing(), (std::vector<std::string>{"a.csv", "b.txt"}));
  EXPECT_EQ(get(path("a.csv")), "one");
  EXPECT_EQ(get(path("b.txt")), "two");
}

TEST_F(OutputFilesTest, WithoutCommitNothingIsLeft) {
  put(path("old.csv"), "old");
  {
    OutputFiles out;
    put(out.add(path("old.csv")), "new, half writ");
    put(out.add(path("b.txt")), "two");
  }  // e.g. an error after the first outputs were written
  EXPECT_EQ(listing(), (std::vector<std::string>{"old.csv"}));
  EXPECT_EQ(get(path("old.csv")), "old");  // an existing target stays as it was
}

TEST_F(OutputFilesTest, AnExceptionInAWriterLeavesNothing) {
  EXPECT_THROW(
      {
        OutputFiles out;
        out.write(path("a.csv"), [](const std::string& t) { put(t, "complete"); });
        out.write(path("b.png"), [](const std::string& t) {
          put(t, "half");
          throw std::runtime_error("disk on fire");
        });
        out.commit();
      },
      std::runtime_error);
  EXPECT_TRUE(listing().empty());
}

TEST_F(OutputFilesTest, AWritersErrorNamesTheTargetNotTheTemporary) {
  OutputFiles out;
  const std::string msg = test::error_of([&] {
    out.write(path("x.npy"), [](const std::string& t) { throw Error(t + ": cannot write"); });
  });
  EXPECT_EQ(msg, path("x.npy") + ": cannot write");
}

TEST_F(OutputFilesTest, RefusesBadTargetsUpFront) {
  OutputFiles out;
  EXPECT_ERROR_HAS(out.add(path("no/such/a.csv")), "does not exist");
  EXPECT_ERROR_HAS(out.add(path("no/such/a.csv")), path("no/such/a.csv"));
  fs::create_directory(path("folder"));
  EXPECT_ERROR_HAS(out.add(path("folder")), "is a folder");
  out.add(path("a.csv"));
  EXPECT_ERROR_HAS(out.add(path("a.csv")), "two outputs");
}

TEST_F(OutputFilesTest, AFileNeverWrittenFailsTheCommitAndLeavesNothing) {
  OutputFiles out;
  put(out.add(path("a.csv")), "one");
  out.add(path("b.csv"));  // never written
  EXPECT_ERROR_HAS(out.commit(), path("b.csv") + ": was not written");
  EXPECT_TRUE(listing().empty());
}

TEST_F(OutputFilesTest, AFailedRenameRemovesTheFilesRenamedBefore) {
  OutputFiles out;
  put(out.add(path("a.csv")), "one");
  const std::string b = out.add(path("b.csv"));
  put(b, "two");
  // The target turns into a non-empty folder after add(): rename(2) cannot replace it.
  fs::create_directories(path("b.csv/inside"));
  EXPECT_ERROR_HAS(out.commit(), "no output of this command was kept");
  EXPECT_EQ(listing(), (std::vector<std::string>{"b.csv"}));  // the folder only
  EXPECT_FALSE(fs::exists(b));
}

TEST_F(OutputFilesTest, WriteFileAtomicallyReplacesOnlyOnSuccess) {
  put(path("a.txt"), "old");
  EXPECT_THROW(write_file_atomically(path("a.txt"),
                                     [](const std::string& t) {
                                       put(t, "ne");
                                       throw Error("interrupted");
                                     }),
               Error);
  EXPECT_EQ(get(path("a.txt")), "old");
  write_file_atomically(path("a.txt"), [](const std::string& t) { put(t, "new"); });
  EXPECT_EQ(get(path("a.txt")), "new");
  EXPECT_EQ(listing(), (std::vector<std::string>{"a.txt"}));
}

// The library's writers go through it: a set with an .npy file and a ROS map (YAML + PGM) that
// fails later leaves none of them; committed, all three are there and read back.
TEST_F(OutputFilesTest, LibraryWritersJoinASet) {
  NpyArray a;
  a.dtype = "float64";
  a.shape = {2};
  a.bytes.assign(16, 0);
  grid::OccupancyGrid2 occ(grid::GridGeometry2::make(Vec2i(4, 3), Vec2::Zero(), 0.5, "test"));
  {
    OutputFiles out;
    out.write(path("a.npy"), [&](const std::string& t) { write_npy(t, a); });
    write_ros_map(out, path("m.yaml"), occ);
    EXPECT_ERROR_HAS(out.write(path("no/dir/x.png"), [](const std::string&) {}), "does not exist");
  }
  EXPECT_TRUE(listing().empty());
  {
    OutputFiles out;
    out.write(path("a.npy"), [&](const std::string& t) { write_npy(t, a); });
    write_ros_map(out, path("m.yaml"), occ);
    out.commit();
  }
  EXPECT_EQ(listing(), (std::vector<std::string>{"a.npy", "m.pgm", "m.yaml"}));
  EXPECT_EQ(read_npy(path("a.npy")).shape, a.shape);
  EXPECT_EQ(read_ros_map(path("m.yaml")).occupancy.size(), Vec2i(4, 3));
}

TEST_F(OutputFilesTest, WriteNpyInPlaceAndAFailedWriteKeepsTheOldFile) {
  NpyArray a;
  a.dtype = "uint8";
  a.shape = {3};
  a.bytes = {1, 2, 3};
  write_npy(path("a.npy"), a);
  NpyArray b = read_npy(path("a.npy"));
  b.bytes[0] = 9;
  write_npy(path("a.npy"), b);  // the same path in and out
  EXPECT_EQ(read_npy(path("a.npy")).bytes[0], 9);
  NpyArray bad = b;
  bad.bytes.pop_back();  // refused before anything is written
  EXPECT_THROW(write_npy(path("a.npy"), bad), Error);
  EXPECT_EQ(read_npy(path("a.npy")).bytes[0], 9);
  EXPECT_EQ(listing(), (std::vector<std::string>{"a.npy"}));
}

// An MCAP file appears on close(); a writer dropped while an exception unwinds leaves none.
TEST_F(OutputFilesTest, McapAppearsOnCloseAndNotAfterAnException) {
  {
    McapWriter w(path("ok.mcap"));
    w.add_channel("/a", "json", 0);
    EXPECT_FALSE(fs::exists(path("ok.mcap")));
    w.close();
  }
  EXPECT_TRUE(fs::exists(path("ok.mcap")));
  try {
    McapWriter w(path("bad.mcap"));
    const uint16_t c = w.add_channel("/a", "json", 0);
    w.write_message(c, 1, 1, "{}");
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(listing(), (std::vector<std::string>{"ok.mcap"}));
}

}  // namespace
}  // namespace rhap::io

// Writes go to a temporary name and are renamed into place: a failure leaves nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/error.h"
#include "common/image/atomic_file.h"
#include "common/image/exr.h"
#include "common/image/png.h"
#include "scratch_dir.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(AtomicFile, TemporaryNameIsBesideTheTargetSoTheRenameStaysOnOneFileSystem) {
  const std::string t = temporary_name_for("/some/dir/frame.exr");
  EXPECT_EQ(fs::path(t).parent_path(), fs::path("/some/dir"));
  EXPECT_EQ(t.rfind("/some/dir/frame.exr.tmp.", 0), 0u) << t;
  EXPECT_NE(temporary_name_for("x.png"), temporary_name_for("x.png"));
}

TEST(AtomicFile, SuccessfulWriteReplacesTheTargetAndLeavesNoTemporary) {
  testing::ScratchDir dir("atomic-ok");
  std::ofstream(dir.file("out.txt")) << "old";
  write_atomically(dir.file("out.txt"),
                   [](const std::string& temp) { std::ofstream(temp) << "new"; });
  EXPECT_EQ(read_text(dir.file("out.txt")), "new");
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(AtomicFile, WriterThatFailsHalfwayLeavesTheOldFileAndNoTemporary) {
  testing::ScratchDir dir("atomic-fail");
  std::ofstream(dir.file("out.exr")) << "old contents";
  std::string temp_seen;
  try {
    write_atomically(dir.file("out.exr"), [&](const std::string& temp) {
      temp_seen = temp;
      std::ofstream(temp) << "half a fi";
      throw std::runtime_error("disk full");
    });
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, dir.file("out.exr"));  // the user's name, not the temporary's
    EXPECT_NE(e.message().find("disk full"), std::string::npos);
  }
  EXPECT_FALSE(temp_seen.empty());
  EXPECT_FALSE(fs::exists(temp_seen));
  EXPECT_EQ(read_text(dir.file("out.exr")), "old contents");
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(AtomicFile, MissingDirectoryIsAnErrorAndCreatesNothing) {
  testing::ScratchDir dir("atomic-nodir");
  const std::string target = dir.file("no/such/dir/frame.exr");
  Frame f(2, 2);
  try {
    write_exr(f, target);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, target);
    EXPECT_NE(e.message().find("does not exist"), std::string::npos) << e.message();
  }
  EXPECT_THROW(write_png(f, target + ".png"), Error);
  EXPECT_EQ(dir.entries(), 0u);
}

TEST(AtomicFile, TargetThatIsADirectoryIsAnErrorAndLeavesNoTemporary) {
  testing::ScratchDir dir("atomic-isdir");
  fs::create_directory(dir.file("frame.png"));
  Frame f(2, 2);
  EXPECT_THROW(write_png(f, dir.file("frame.png")), Error);
  EXPECT_EQ(dir.entries(), 1u);  // just the directory
  EXPECT_TRUE(fs::is_directory(dir.file("frame.png")));
}

TEST(AtomicFile, FailedExrWriteKeepsThePreviousFrameFile) {
  testing::ScratchDir dir("atomic-exr");
  Frame good(3, 3);
  good.metadata["run"] = "first";
  write_exr(good, dir.file("f.exr"));
  Frame bad(3, 3);
  bad.rgba.pop_back();
  EXPECT_THROW(write_exr(bad, dir.file("f.exr")), Error);
  EXPECT_EQ(read_exr(dir.file("f.exr")).metadata.at("run"), "first");
  EXPECT_EQ(dir.entries(), 1u);
}

}  // namespace
}  // namespace isotrace

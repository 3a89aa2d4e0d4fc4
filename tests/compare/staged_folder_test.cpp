// A report folder is replaced as one unit: the staged folder appears whole, or not at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.h"
#include "compare/report/staged_folder.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/read_text.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;
using test_support::read_text_file;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

TEST(StagedFolder, ANewFolderAppearsOnlyAtCommitAndWithItsParents) {
  testing::ScratchDir scratch("staged-new");
  const std::string dir = scratch.file("out/compare");
  StagedFolder staged(dir);
  write(fs::path(staged.path()) / "report.json", "{}");
  EXPECT_FALSE(fs::exists(dir)) << "nothing in place before the commit";
  staged.commit({});
  EXPECT_EQ(read_text_file(fs::path(dir) / "report.json"), "{}");
  EXPECT_FALSE(fs::exists(staged.path()));
}

TEST(StagedFolder, WithoutACommitTheStagingFolderGoesAndTheEarlierReportStays) {
  testing::ScratchDir scratch("staged-abandoned");
  const fs::path dir = scratch.path() / "report";
  fs::create_directory(dir);
  write(dir / "report.json", "earlier");
  std::string staging;
  try {
    StagedFolder staged(dir.string());
    staging = staged.path();
    write(fs::path(staging) / "report.json", "new, half written");
    throw Error("the disk filled up");
  } catch (const Error&) {
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(read_text_file(dir / "report.json"), "earlier");
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch.path()), fs::directory_iterator()), 1);
}

TEST(StagedFolder, TheEarlierReportIsReplacedAndTheUsersOwnFilesAreKept) {
  testing::ScratchDir scratch("staged-replace");
  const fs::path dir = scratch.path() / "report";
  fs::create_directories(dir / "notes");
  write(dir / "report.json", "earlier");
  write(dir / "reference.exr", "earlier's path");
  write(dir / "mine.txt", "the user's");
  write(dir / "notes" / "n.md", "the user's folder");
  StagedFolder staged((dir / "").string());  // a trailing slash names the same folder
  write(fs::path(staged.path()) / "report.json", "new");
  staged.commit({"report.json", "reference.exr"});
  EXPECT_EQ(read_text_file(dir / "report.json"), "new");
  EXPECT_FALSE(fs::exists(dir / "reference.exr")) << "the earlier report's own file";
  EXPECT_EQ(read_text_file(dir / "mine.txt"), "the user's");
  EXPECT_EQ(read_text_file(dir / "notes" / "n.md"), "the user's folder");
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch.path()), fs::directory_iterator()), 1)
      << "no staging or set-aside folder left beside it";
}

TEST(StagedFolder, AFolderReachedThroughALinkIsReplacedWhereItLiesAndTheLinkStays) {
  testing::ScratchDir scratch("staged-link");
  const fs::path real = scratch.path() / "real", link = scratch.path() / "link";
  fs::create_directory(real);
  write(real / "report.json", "earlier");
  write(real / "mine.txt", "the user's");
  fs::create_directory_symlink(real, link);
  StagedFolder staged(link.string());
  write(fs::path(staged.path()) / "report.json", "new");
  staged.commit({"report.json"});
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_text_file(link / "report.json"), "new");
  EXPECT_EQ(read_text_file(real / "mine.txt"), "the user's");
}

TEST(StagedFolder, AFileWhereTheFolderGoesIsAnErrorNamingIt) {
  testing::ScratchDir scratch("staged-file");
  write(scratch.path() / "report", "a file");
  try {
    StagedFolder staged(scratch.file("report"));
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, scratch.file("report"));
    EXPECT_EQ(e.key(), "-o");
  }
}

}  // namespace
}  // namespace isotrace

// Output paths are checked before any work: missing folders, directories, read-only places.
#include "mamp/core/output_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <optional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mamp/core/input_error.h"
#include "support/test_paths.h"

namespace mamp {
namespace {

using ::testing::HasSubstr;

/// The InputError checkWritableFile(path) throws, or none.
std::optional<InputError> writableError(const std::string& path) {
  try {
    checkWritableFile(path, "the plan file");
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

TEST(OutputFile, RejectsWhatCannotBeWrittenAndCreatesNothing) {
  const std::string dir = test::temporaryDirectory() + "/writable";
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  // A new file in an existing folder, an existing file, a bare name in the working folder.
  EXPECT_FALSE(writableError(dir + "/plan.json"));
  EXPECT_FALSE(std::ifstream(dir + "/plan.json").good()) << "checkWritableFile created the file";
  std::ofstream(dir + "/plan.json") << "{}";
  EXPECT_FALSE(writableError(dir + "/plan.json"));
  EXPECT_FALSE(writableError("plan-that-is-never-written.json"));

  const std::string missing = dir + "/no/such/dir/plan.json";
  auto e = writableError(missing);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), missing);
  EXPECT_EQ(std::string(e->what()), missing + ": error: cannot write the plan file: folder " + dir +
                                        "/no/such/dir does not exist");
  EXPECT_FALSE(std::ofstream(missing).good());  // what writing it would have met

  e = writableError(dir);
  ASSERT_TRUE(e);
  EXPECT_EQ(std::string(e->what()),
            dir + ": error: is a directory; expected a name for the plan file");

  e = writableError(dir + "/plan.json/x.json");  // the "folder" is a file
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), dir + "/plan.json/x.json");
  EXPECT_THAT(e->problem(), HasSubstr(dir + "/plan.json is not a folder"));

  EXPECT_TRUE(writableError(""));
}

TEST(OutputFile, RejectsAReadOnlyFolderAndFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
  const std::string dir = test::temporaryDirectory() + "/readonly";
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  std::ofstream(dir + "/old.json") << "{}";
  ASSERT_EQ(::chmod((dir + "/old.json").c_str(), 0444), 0);
  ASSERT_EQ(::chmod(dir.c_str(), 0555), 0);
  const auto newFile = writableError(dir + "/new.json");
  const auto oldFile = writableError(dir + "/old.json");
  ::chmod(dir.c_str(), 0755);
  ASSERT_TRUE(newFile);
  EXPECT_THAT(newFile->problem(), HasSubstr("folder " + dir + " is not writable"));
  ASSERT_TRUE(oldFile);
  EXPECT_THAT(oldFile->problem(), HasSubstr("the file is not writable"));
}

}  // namespace
}  // namespace mamp

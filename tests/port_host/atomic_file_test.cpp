// port/host/atomic_file and staged_dir: a target is either its previous
// content or the whole new one, and nothing temporary is left behind.
#include "port/host/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "port/host/staged_dir.hpp"

namespace namo::port::host {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("namo_atomic_test_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  [[nodiscard]] std::size_t entries() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(path)) n += e.path().filename() != "keep" ? 1 : 0;
    return n;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicFile, ReplacesTheTargetOnlyOnCommit) {
  TempDir d;
  const std::string target = (d.path / "plan.json").string();
  std::string error;
  ASSERT_TRUE(writeFileAtomically(target, "old", error)) << error;
  {
    AtomicFile f;
    ASSERT_TRUE(f.open(target, error)) << error;
    ASSERT_TRUE(f.write("new content"));
    EXPECT_EQ(slurp(target), "old");  // not yet
    ASSERT_TRUE(f.commit(error)) << error;
  }
  EXPECT_EQ(slurp(target), "new content");
  EXPECT_EQ(d.entries(), 1u);
}

TEST(AtomicFile, AnUncommittedWriteLeavesTheOldFileAndNoTemporary) {
  TempDir d;
  const std::string target = (d.path / "scene.png").string();
  std::string error;
  ASSERT_TRUE(writeFileAtomically(target, "good picture", error));
  {
    AtomicFile f;
    ASSERT_TRUE(f.open(target, error));
    ASSERT_TRUE(f.write("half a pic"));
  }  // dropped: as when a writer fails midway
  EXPECT_EQ(slurp(target), "good picture");
  EXPECT_EQ(d.entries(), 1u);
}

TEST(AtomicFile, AMissingDirectoryIsAnErrorNamingTheTarget) {
  std::string error;
  EXPECT_FALSE(writeFileAtomically("/nonexistent/dir/plan.json", "x", error));
  EXPECT_NE(error.find("/nonexistent/dir/plan.json: cannot write"), std::string::npos) << error;
}

TEST(AtomicFile, DevicesAreWrittenInPlace) {
  std::string error;
  EXPECT_TRUE(writeFileAtomically("/dev/null", "discarded", error)) << error;
  EXPECT_FALSE(writeFileAtomically("/dev/full", "no room", error));
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
}

TEST(StagedDirectory, AppearsWholeAndReplacesOnlyItsOwnKind) {
  TempDir d;
  const std::string target = (d.path / "run").string();
  std::string error;
  {
    StagedDirectory s;
    ASSERT_TRUE(s.open(target, false, "run.txt", error)) << error;
    ASSERT_TRUE(writeFileAtomically(s.path() + "run.txt", "seed 1\n", error));
    ASSERT_TRUE(writeFileAtomically(s.path() + "scene.png", "old picture", error));
    EXPECT_FALSE(fs::exists(target));  // not before commit
    ASSERT_TRUE(s.commit(error)) << error;
  }
  EXPECT_EQ(slurp(fs::path(target) / "run.txt"), "seed 1\n");
  {
    StagedDirectory s;
    EXPECT_FALSE(s.open(target, false, "run.txt", error));  // exists, no --force
    EXPECT_NE(error.find("exists and is not empty"), std::string::npos) << error;
  }
  {
    StagedDirectory s;
    ASSERT_TRUE(s.open(target, true, "run.txt", error)) << error;
    ASSERT_TRUE(writeFileAtomically(s.path() + "run.txt", "seed 2\n", error));
  }  // dropped: the old run stays
  EXPECT_EQ(slurp(fs::path(target) / "run.txt"), "seed 1\n");
  {
    StagedDirectory s;
    ASSERT_TRUE(s.open(target + "/", true, "run.txt", error)) << error;
    ASSERT_TRUE(writeFileAtomically(s.path() + "run.txt", "seed 3\n", error));
    ASSERT_TRUE(s.commit(error)) << error;
  }
  EXPECT_EQ(slurp(fs::path(target) / "run.txt"), "seed 3\n");
  EXPECT_FALSE(fs::exists(fs::path(target) / "scene.png"));  // nothing of the old run survives
  EXPECT_EQ(d.entries(), 1u);                               // no temporary or old sibling left

  const fs::path mine = d.path / "mine";
  fs::create_directories(mine);
  std::ofstream(mine / "notes.txt") << "mine";
  StagedDirectory s;
  EXPECT_FALSE(s.open(mine.string(), true, "run.txt", error));
  EXPECT_NE(error.find("has no run.txt"), std::string::npos) << error;
  EXPECT_TRUE(fs::exists(mine / "notes.txt"));
}

}  // namespace
}  // namespace namo::port::host

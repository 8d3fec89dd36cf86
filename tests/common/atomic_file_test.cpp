// Atomic writes: the old or the new contents, never a part, and nothing left of a killed write.
#include "common/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "common/errors.hpp"

namespace ilosa {
namespace {

namespace fs = std::filesystem;

fs::path fresh_directory(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// A process id that is certainly not running: a child that has exited and been reaped.
pid_t reaped_child_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(AtomicFile, WritesAndReplacesTheWholeContents) {
  const auto dir = fresh_directory("atomic_replace");
  const std::string path = (dir / "model.json").string();
  write_file_atomically(path, "old");
  write_file_atomically(path, "new contents");
  EXPECT_EQ(read_file(path), "new contents");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, RemovesTheTemporaryFileOfAKilledWriterButNotOfALiveOne) {
  const auto dir = fresh_directory("atomic_stale");
  const std::string path = (dir / "model.json").string();
  const std::string stale = path + ".tmp." + std::to_string(reaped_child_pid());
  const std::string live = path + ".tmp." + std::to_string(::getppid());
  const std::string other = (dir / "other.json.tmp.1").string();
  for (const auto& file : {stale, live, other}) std::ofstream(file) << "partial";
  write_file_atomically(path, "complete");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));   // another process may be writing right now
  EXPECT_TRUE(fs::exists(other));  // not a temporary of this file
  EXPECT_EQ(read_file(path), "complete");
}

TEST(AtomicFile, AnUnwritableDirectoryIsAnErrorNamingThePath) {
  try {
    write_file_atomically("/nonexistent-directory/model.json", "x");
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-directory/model.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace ilosa

// Atomic output files: what a signal handler leaves of a write under way, and the checks
// commands make of output paths before their work.
#include "base/atomic_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "base/input_error.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

bool has_temp_file(const fs::path& dir) {
  for (const auto& f : fs::directory_iterator(dir))
    if (!atomic_temp_target(f.path().filename().string()).empty()) return true;
  return false;
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("animat_atomic_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// What the commands' SIGINT/SIGTERM handler calls: the temporary file of a write under way is
// removed, and the target is either absent or whole.
TEST_F(AtomicFile, PendingTemporaryFilesAreRemovedMidWrite) {
  const std::string content(256 << 20, 'x');
  const fs::path target = dir_ / "big.bin";
  for (int attempt = 0; attempt < 10; ++attempt) {
    std::atomic<bool> done{false};
    std::thread writer([&] {
      try {
        write_file_atomic(target, content);
      } catch (const InputError&) {
      }
      done = true;
    });
    bool seen = false;
    while (!done && !seen) {
      seen = has_temp_file(dir_);
      if (seen) remove_pending_temp_files();
    }
    writer.join();
    EXPECT_FALSE(has_temp_file(dir_));
    if (fs::exists(target)) {
      EXPECT_EQ(fs::file_size(target), content.size());
    }
    if (seen) return;
    fs::remove(target);
  }
  GTEST_SKIP() << "no write was seen under way";
}

TEST_F(AtomicFile, OutputPathsAreCheckedBeforeTheWork) {
  EXPECT_NO_THROW(check_output_file(dir_ / "new.csv"));
  EXPECT_NO_THROW(check_output_file("/dev/null"));
  EXPECT_THROW(check_output_file(dir_), InputError);
  EXPECT_THROW(check_output_file(dir_ / "missing" / "x.csv"), InputError);
  fs::create_symlink(dir_ / "nowhere", dir_ / "dead");
  EXPECT_THROW(check_output_file(dir_ / "dead"), InputError);
  EXPECT_NO_THROW(check_output_dir(dir_ / "a" / "b"));
  std::ofstream(dir_ / "file") << "x";
  EXPECT_THROW(check_output_dir(dir_ / "file"), InputError);
  EXPECT_THROW(check_output_dir(dir_ / "file" / "sub"), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "a"));  // checking makes nothing
}

}  // namespace
}  // namespace animat

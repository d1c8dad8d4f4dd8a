// The run directory's record of what it made: only recorded files are removed, checkpoints are
// ordered by generation (not as text), and links are never written through.
#include "engine/evolution/run_directory.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "base/input_error.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

class RunDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("animat_run_dir_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(RunDirectoryTest, CheckpointsAreOrderedByGenerationPastSixDigits) {
  RunDirectory run = RunDirectory::create(root_ / "run");
  for (const char* name :
       {"checkpoint_1000000.yaml", "checkpoint_999999.yaml", "checkpoint_10000000.yaml"})
    run.write(name, "x");
  const std::vector<fs::path> all = run.checkpoints();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].filename(), "checkpoint_999999.yaml");
  EXPECT_EQ(all[1].filename(), "checkpoint_1000000.yaml");
  EXPECT_EQ(all[2].filename(), "checkpoint_10000000.yaml");
  EXPECT_EQ(checkpoint_generation("checkpoint_000012.yaml"), 12);
  EXPECT_EQ(checkpoint_generation("checkpoint_12.yaml"), -1);
  EXPECT_EQ(checkpoint_generation("checkpoint_00001x.yaml"), -1);
}

TEST_F(RunDirectoryTest, OnlyWhatItMadeIsRemoved) {
  const fs::path dir = root_ / "run";
  {
    RunDirectory run = RunDirectory::create(dir);
    run.write("generations.csv", "g\n");
  }
  // Look-alike temporary files the run never made.
  for (const char* mine : {".champion.yaml.tmp.backup", ".generations.csv.tmp.Zz9Zz9"})
    std::ofstream(dir / mine) << "mine";
  {
    RunDirectory run = RunDirectory::acquire(dir);
    EXPECT_EQ(run.remove_run_files(true), 1);  // generations.csv
    run.remove("checkpoint_000002.yaml");      // not recorded: nothing to do
  }
  EXPECT_FALSE(fs::exists(dir / "generations.csv"));
  for (const char* mine : {".champion.yaml.tmp.backup", ".generations.csv.tmp.Zz9Zz9"})
    EXPECT_TRUE(fs::exists(dir / mine)) << mine;
  // A file of the user's under a run file's name: the run would overwrite it, so it is refused.
  std::ofstream(dir / "checkpoint_000002.yaml") << "mine";
  EXPECT_THROW(RunDirectory::acquire(dir), InputError);
}

TEST_F(RunDirectoryTest, LinksAreNeverWrittenThrough) {
  const fs::path dir = root_ / "run";
  { RunDirectory::create(dir).write("generations.csv", "g\n"); }
  std::ofstream(root_ / "notes.txt") << "notes";
  fs::remove(dir / "generations.csv");
  fs::create_symlink("../notes.txt", dir / "generations.csv");
  EXPECT_THROW(RunDirectory::acquire(dir), InputError);
  std::ifstream in(root_ / "notes.txt");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "notes");
}

}  // namespace
}  // namespace animat

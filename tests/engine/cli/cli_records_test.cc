// What the commands report and record beyond their results: summary's table of odd runs, a run
// directory's provenance and JSON Lines log, the progress of long jobs, and the notes about the
// environment.
#include "tests/engine/cli/cli_fixture.h"

namespace animat_test {
namespace {

// The lines of `text` that begin with `prefix`.
std::vector<std::string> lines_with(const std::string& text, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) out.push_back(line);
  return out;
}

// The same folder named twice, and the same library reached through a link: each plugin once.
TEST_F(Cli, APluginFolderNamedTwiceIsLoadedOnce) {
  const fs::path examples = fs::path(ANIMAT_BINARY).parent_path() / "plugin_examples";
  fs::create_directories(dir_ / "p");
  fs::create_directories(dir_ / "links");
  fs::copy_file(examples / "example_task.so", dir_ / "p" / "example_task.so");
  fs::create_symlink(dir_ / "p" / "example_task.so", dir_ / "links" / "task.so");
  const std::string p = (dir_ / "p").string(), l = (dir_ / "links").string();
  const Result r = run("plugins", "ANIMAT_PLUGIN_PATH=" + p + ":" + p + ":" + l);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(lines_with(r.out, "distance ").size(), 1u) << r.out;
}

TEST_F(Cli, ABadLaneTargetIsNotedOnce) {
  const fs::path exp = write("tiny.yaml", kTiny);
  const Result r = run("evolve " + exp.string() + " --generations 1 --out " + (dir_ / "r").string(),
                       "ANIMAT_LANE_TARGET=v9");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "animat: note: ANIMAT_LANE_TARGET=v9 is not build, v3 or v4; ignored\n");
}

}  // namespace
}  // namespace animat_test

// An error inside the parallel evaluation reaches the user as one line and exit code 2, never
// as an abort; a scene that cannot start is refused by the checks before any work. Through the
// real build/animat binary; file trees are compared before and after.
#include <gtest/gtest.h>

#include <string>

#include "tests/engine/cli/cli_fixture.h"

namespace {

using namespace animat_test;

class CliParallelErrors : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    fs::create_directories(work());
  }
  // Where the commands run, apart from the fixture's own out and err files.
  fs::path work() const { return dir_ / "w"; }
};

// The keys of a tiny run, after a header and a name.
const std::string kTinyKeys =
    "development: {steps: 200, max_cells: 12}\n"
    "tests: {locomotion_steps: 200, settle_steps: 20, food_steps: 200}\n"
    "fitness: {t_max: 200}\n"
    "ga: {population: 6, elitism: 1, tournament: 2, max_generations: 1}\n";

TEST_F(CliParallelErrors, ARowsBodyAboveMaxCellsIsRefusedByEvolveAndValidate) {
  const fs::path out = work() / "run";
  const auto before = tree(work());
  // The embedded experiment's default rows have 14 cells, its development.max_cells is 12.
  const Result r = run("evolve --set scene.start=body --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_TRUE(has(r.err,
                  "animat: --set: scene.start: the body of scene.rows has 14 cells, more than "
                  "development.max_cells (12)"))
      << r.err;
  EXPECT_EQ(tree(work()), before);

  const fs::path e = write("w/e.yaml", kHeader + "name: rows\nscene: {start: body}\n" + kTinyKeys);
  const auto written = tree(work());
  const Result v = run("validate " + e.string());
  EXPECT_EQ(v.code, 2) << v.err;
  EXPECT_EQ(lines(v.err), 1) << v.err;
  EXPECT_TRUE(has(v.err, e.string() + ":4:")) << v.err;
  EXPECT_TRUE(has(v.err, "14 cells, more than development.max_cells (12)")) << v.err;
  const Result ev = run("evolve " + e.string() + " --out " + out.string());
  EXPECT_EQ(ev.code, 2) << ev.err;
  EXPECT_EQ(lines(ev.err), 1) << ev.err;
  EXPECT_EQ(tree(work()), written);
}

// A body file larger than development.max_cells: validate refuses it as every run command does,
// with one line, before any thread of the evaluation starts.
TEST_F(CliParallelErrors, AnErrorInTheParallelEvaluationIsOneLineAndExitCode2) {
  const std::string body = ANIMAT_SOURCE_DIR "/experiments/bodies/reference_32.yaml";
  const fs::path e = write(
      "w/e.yaml", kHeader + "name: body\nscene: {start: body, body: " + body + "}\n" + kTinyKeys);
  const auto before = tree(work());
  const Result v = run("validate " + e.string());
  EXPECT_EQ(v.code, 2) << v.err;
  EXPECT_EQ(lines(v.err), 1) << v.err;
  EXPECT_TRUE(has(v.err, "scene.body: " + body + " has 32 cells, more than development.max_cells"))
      << v.err;
  for (const std::string threads : {"1", "2"}) {
    const Result r = run(
        "evolve " + e.string() + " --threads " + threads + " --out " + (work() / "run").string(),
        "timeout 120");
    EXPECT_EQ(r.code, 2) << threads << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_TRUE(has(r.err, "animat: " + e.string() + ":4:")) << r.err;
    EXPECT_TRUE(
        has(r.err, "scene.body: " + body + " has 32 cells, more than development.max_cells (12)"))
        << r.err;
    EXPECT_EQ(tree(work()), before);
  }
}

}  // namespace

// What produced an output is recorded in it: the version, the commit, the build and the run's
// parallelism (base/provenance.h).
#include "tests/engine/cli/cli_fixture.h"

namespace animat_test {
namespace {

TEST_F(Cli, VersionNamesTheCommitTheCompilerAndTheLaneTarget) {
  const Result r = run("--version");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("animat ", 0), 0u) << r.out;
  for (const char* field :
       {"\ncommit: ", "\ncompiler: ", "\nbuild: ", "\nlane loops at run time: "})
    EXPECT_NE(r.out.find(field), std::string::npos) << field << "\n" << r.out;
}

TEST_F(Cli, AMisspeltCommandGetsTheNearestName) {
  const Result r = run("evolv");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("unknown command 'evolv'; did you mean 'evolve'?"), std::string::npos)
      << r.err;
  const Result none = run("");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("a command is required: one of genome,"), std::string::npos) << none.err;
  const Result far = run("zzzzzz");
  EXPECT_EQ(far.code, 2);
  EXPECT_NE(far.err.find("the commands are genome,"), std::string::npos) << far.err;
}

TEST_F(Cli, EveryStartAndResumeOfARunIsRecorded) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
  ASSERT_EQ(
      run("evolve " + exp.string() + " --generations 1 --threads 1 --out " + run_dir.string()).code,
      0);
  ASSERT_EQ(run("evolve --resume " + run_dir.string() + " --generations 2 --threads 2").code, 0);
  const std::string p = slurp(run_dir / "provenance.yaml");
  EXPECT_EQ(p.rfind("sessions:\n  - from_generation: 0\n    version: ", 0), 0u) << p;
  EXPECT_NE(p.find("  - from_generation: 1\n"), std::string::npos) << p;
  EXPECT_NE(p.find("    threads: 1\n"), std::string::npos) << p;
  EXPECT_NE(p.find("    threads: 2\n"), std::string::npos) << p;
  for (const char* key :
       {"commit", "dirty", "compiler", "build", "lanes", "host", "ranks", "batch_lanes", "started"})
    EXPECT_NE(p.find(std::string("    ") + key + ": "), std::string::npos) << key;
  EXPECT_NE(slurp(run_dir / "champion.yaml").find("  program: \"animat "), std::string::npos);
  EXPECT_NE(slurp(run_dir / "evolve.log").find("provenance: version="), std::string::npos);
}

TEST_F(Cli, AssayCsvAndReplayPageCarryTheProvenance) {
  const std::string genome = ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed6.yaml";
  const fs::path csv = dir_ / "assay.csv", html = dir_ / "r.html";
  const Result a =
      run("assay " + genome + " --placements 2 --forage-tests 1 --csv " + csv.string());
  ASSERT_EQ(a.code, 0) << a.err;
  const std::string text = slurp(csv);
  EXPECT_FALSE(csv_body(text).empty()) << text;
  EXPECT_NE(text.find("; threads="), std::string::npos) << text;
  const Result r = run("replay " + genome + " --html " + html.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(html).find("\"provenance\":{\"version\":"), std::string::npos);
}

}  // namespace
}  // namespace animat_test

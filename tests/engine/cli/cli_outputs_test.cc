// What the commands write besides their results: the provenance of every output (the version,
// the commit, the build, the parallelism; base/provenance.h) and the genomes a run keeps.
#include <regex>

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
  const std::string champion = slurp(run_dir / "champion.yaml");
  for (const char* key : {"  program: \"animat ", "  host: ", "  threads: \"2\"\n", "  started: "})
    EXPECT_NE(champion.find(key), std::string::npos) << key << "\n" << champion;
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

// The sweep writes its table, CSV and curves; a bad sweep is one located line, exit 2, nothing
// written.
TEST_F(Cli, RobustnessSweepsAPerturbationAndRefusesABadSweep) {
  const std::string genome = ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed6.yaml";
  const fs::path csv = dir_ / "r.csv", svg = dir_ / "r.svg";
  const Result r = run("robustness " + genome +
                       " --sweep perturbation.sensor_noise=0,0.5 --draws 2 --placements 2 "
                       "--threads 2 --csv " +
                       csv.string() + " --svg " + svg.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("perturbation.sensor_noise: 2 draws per size"), std::string::npos) << r.out;
  EXPECT_EQ(lines(csv_body(slurp(csv))), 1 + 2 * 2) << slurp(csv);
  EXPECT_NE(slurp(svg).find("reach rate"), std::string::npos);
  const fs::path none = dir_ / "none.csv";
  for (const std::string bad : {"perturbation.seed=1,2", "perturbation.sensor_noise=-1",
                                "perturbation.sensor_noise", "perturbation.sensor_nose=1"}) {
    const Result b = run("robustness " + genome + " --sweep " + bad + " --csv " + none.string());
    EXPECT_EQ(b.code, 2) << bad;
    EXPECT_EQ(lines(b.err), 1) << b.err;
    EXPECT_NE(b.err.find("--sweep"), std::string::npos) << b.err;
    EXPECT_FALSE(fs::exists(none)) << bad;
  }
}

// champion.yaml's origin names the generation its fitness comes from; best.yaml and every
// entry of the hall of fame are scored on the same held-out placements, and each reproduces its
// fitness.
TEST_F(Cli, TheChampionSaysItsGenerationAndTheBestSoFarIsScoredOnHeldOutPlacements) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
  const Result evolved =
      run("evolve " + exp.string() + " --out " + run_dir.string() + " --set ga.max_generations=6");
  ASSERT_EQ(evolved.code, 0) << evolved.err;
  EXPECT_TRUE(has(evolved.out, "best so far on the held-out placements: fitness ")) << evolved.out;
  const auto origin = [](const std::string& genome, const std::string& key) {
    std::smatch m;
    std::regex_search(genome, m, std::regex("\n  " + key + ": \"([^\"]*)\"\n"));
    return m.size() > 1 ? m[1].str() : std::string();
  };
  const std::string champion = slurp(run_dir / "champion.yaml");
  const std::string generation = origin(champion, "generation");
  const std::string fitness = origin(champion, "fitness");
  ASSERT_FALSE(fitness.empty()) << champion;
  EXPECT_TRUE(has(slurp(run_dir / "champions.yaml"),
                  "- {generation: " + generation + ", fitness: " + fitness + ","));
  std::string seed;
  for (int rank = 1; rank <= 3; ++rank) {
    SCOPED_TRACE(rank);
    const fs::path g = dir_ / ("rank" + std::to_string(rank) + ".yaml");
    const Result w = run("genome --from-run " + run_dir.string() + " --rank " +
                         std::to_string(rank) + " --out " + g.string());
    if (w.code != 0 && has(w.err, "holds")) break;  // fewer distinct bests than that
    ASSERT_EQ(w.code, 0) << w.err;
    if (rank == 1) {
      seed = origin(slurp(g), "evaluation_seed");
      EXPECT_EQ(origin(slurp(run_dir / "best.yaml"), "fitness"), origin(slurp(g), "fitness"));
      EXPECT_EQ(origin(slurp(run_dir / "best.yaml"), "evaluation_seed"), seed);
    }
    EXPECT_EQ(origin(slurp(g), "evaluation_seed"), seed);
    const Result a = run("assay " + g.string() + " --placements 2");
    EXPECT_TRUE(has(a.out, ": identical fitness")) << a.out << a.err;
  }
  const Result a = run("assay " + (run_dir / "best.yaml").string() + " --placements 2");
  EXPECT_TRUE(has(a.out, ": identical fitness")) << a.out << a.err;
}

TEST_F(Cli, AGenerationsBestReplaysFromTheRunDirectory) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run", g = dir_ / "g1.yaml";
  ASSERT_EQ(run("evolve " + exp.string() + " --out " + run_dir.string()).code, 0);
  const Result w =
      run("genome --from-run " + run_dir.string() + " --generation 1 --out " + g.string());
  ASSERT_EQ(w.code, 0) << w.err;
  EXPECT_NE(slurp(g).find("  generation: \"1\"\n"), std::string::npos);
  // The experiment it names is relative to the file: the two move together.
  EXPECT_NE(slurp(g).find("  experiment: \"run/experiment.yaml\"\n"), std::string::npos)
      << slurp(g);
  fs::create_directories(dir_ / "moved");
  fs::rename(run_dir, dir_ / "moved" / "run");
  fs::rename(g, dir_ / "moved" / "g1.yaml");
  const Result r = run("replay " + (dir_ / "moved" / "g1.yaml").string() + " --html " +
                       (dir_ / "r.html").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(": identical)"), std::string::npos) << r.out;
  fs::rename(dir_ / "moved" / "run", run_dir);
  const Result best = run("genome --from-run " + run_dir.string() + " --rank 1");
  ASSERT_EQ(best.code, 0) << best.err;
  EXPECT_NE(best.out.find("origin:\n  experiment: "), std::string::npos) << best.out;
  const Result none = run("genome --from-run " + run_dir.string() + " --generation 99");
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(lines(none.err), 1) << none.err;
  EXPECT_NE(none.err.find("--generation 99: not in "), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("(generations 0 to 3)"), std::string::npos) << none.err;
  // A last line torn by a killed process: the whole lines before it are still read.
  const std::string whole = slurp(run_dir / "champions.yaml");
  write("run/champions.yaml", whole + whole.substr(0, whole.find('\n') / 2));
  const Result torn =
      run("genome --from-run " + run_dir.string() + " --generation 2 --out " + g.string());
  EXPECT_EQ(torn.code, 0) << torn.err;
  EXPECT_NE(slurp(g).find("  generation: \"2\"\n"), std::string::npos);
  write("run/champions.yaml", "");
  const Result empty = run("genome --from-run " + run_dir.string() + " --generation 1");
  EXPECT_EQ(empty.code, 2);
  EXPECT_NE(empty.err.find("holds no generation yet"), std::string::npos) << empty.err;
}

// One table of runs and genome files: each champion assayed; the shipped seed-6 champion gives
// its row of docs/reproduction.md.
TEST_F(Cli, SummaryTabulatesRunsAndGenomes) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "tinyrun", csv = dir_ / "s.csv";
  ASSERT_EQ(run("evolve " + exp.string() + " --out " + run_dir.string()).code, 0);
  const std::string seed6 = ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed6.yaml";
  const Result r = run("summary " + run_dir.string() + " " + seed6 + " --csv " + csv.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\n| tinyrun | 1 | 3 | "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n| chemotactic_seed6 | 6 |  |  | 15.038 | 70 / 101 | chambered 12, 10, "
                       "83 / 32 | no | 1.00 / 0.00 | 1.00 / 0.00 | 34 / 34 | 0.89 / 0.89 | 3.0 / "
                       "2.7 | 60 / -83 | 60 / -86 | 9 / 0 | **does not swim, chemotactic** | "
                       "pulsation, slow expansion, fast contraction |\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("chemotactic: 1 of 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nlines: "), std::string::npos) << r.out;
  const std::string body = csv_body(slurp(csv));
  EXPECT_EQ(body.rfind("run,seed,generations,minutes,threads,fitness,", 0), 0u) << body;
  EXPECT_NE(body.find(",shape,cells,chambers,along,across,"), std::string::npos) << body;
  EXPECT_EQ(lines(body), 3);
  const Result bad = run("summary " + (dir_ / "nothing").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
}

TEST_F(Cli, ALocomotionTaskGetsALocomotionVerdict) {
  const Result r = run("assay " ANIMAT_SOURCE_DIR
                       "/experiments/genomes/chemotactic_seed6.yaml --set task=locomotion");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("verdict: does not swim (the task has no food tests)\n"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find(" chemotactic"), std::string::npos) << r.out;
}

TEST_F(Cli, BenchFindsItsShippedScenesFromAnyFolder) {
  const Result r = run("bench precision --quick --genomes 0", "cd " + dir_.string() + " &&");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Pareto"), std::string::npos) << r.out;
}

TEST_F(Cli, ValidateReadsTheFilesAnExperimentNames) {
  const fs::path not_a_genome = write("x.yaml", kTiny);
  const fs::path e = write("e.yaml", kHeader + "scene:\n  start: zygote\n  genome: x.yaml\n");
  const Result r = run("validate " + e.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(e.string() + ":5:11: scene.genome: " + not_a_genome.string() + ":"),
            std::string::npos)
      << r.err;
}

// A cross-validation that would measure nothing: a backend against itself, or horizons out of
// order or twice.
TEST_F(Cli, ValidateRefusesACrossvalOfOneBackendOrUnorderedHorizons) {
  for (const auto& [crossval, why] :
       {std::pair<std::string, std::string>{"crossval: {backends: [native, native]}\n",
                                            "crossval.backends: 'native' is named twice"},
        {"crossval: {horizons: [1, 100, 10]}\n",
         "crossval.horizons: expected increasing steps, "
         "got 10 after 100"},
        {"crossval: {horizons: [1, 10, 10]}\n", "got 10 after 10"}}) {
    const fs::path e = write("e.yaml", kHeader + crossval);
    const Result r = run("validate " + e.string());
    EXPECT_EQ(r.code, 2) << crossval;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
  }
}

TEST_F(Cli, AnalyzeWarnsWhenTheFoodIsOutOfRange) {
  const Result r = run("analyze " ANIMAT_SOURCE_DIR
                       "/experiments/genomes/embryo_1015.yaml --free-steps 10 --average-steps 10 "
                       "--distance 5000 --out " +
                       (dir_ / "a").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: --distance 5000 u is not inside food.range"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace animat_test

// Runs the real build/animat binary and checks exit codes and messages.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tests/engine/cli/cli_fixture.h"

namespace {

using namespace animat_test;

TEST_F(Cli, RandomGenomeFileRoundTripsThroughTheDecoder) {
  const fs::path g = dir_ / "g.yaml";
  ASSERT_EQ(run("genome --random --seed 7 --out " + g.string()).code, 0);
  const Result r = run("genome " + g.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("regulatory units"), std::string::npos);
  EXPECT_EQ(run("genome --random --seed 7").out, slurp(g));  // stdout and file agree
}

TEST_F(Cli, MalformedGenomeFileExitsTwoWithOneLine) {
  const fs::path bad = write(
      "bad.yaml",
      "format: animat-genome\nversion: 1\nelements:\n  - {type: Q, sign: +1, coords: [1, 2]}\n");
  const Result r = run("genome " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ":4:12: elements[0].type"), std::string::npos) << r.err;
}

TEST_F(Cli, BinaryGarbageExitsTwo) {
  const fs::path bad = write("garbage.bin", std::string("\0\x01\x02\xff\xfe", 5));
  const Result r = run("genome " + bad.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST_F(Cli, UnknownFlagAndMissingArgumentsExitTwo) {
  EXPECT_EQ(run("genome --frobnicate").code, 2);
  EXPECT_EQ(run("genome").code, 2);
  EXPECT_EQ(run("genome --random --demo").code, 2);
  EXPECT_EQ(run("nosuchcommand").code, 2);
  EXPECT_EQ(run("genome --random --seed notanumber").code, 2);
}

TEST_F(Cli, UnwritableOutputExitsTwoAndLeavesNothing) {
  const Result r = run("genome --random --seed 1 --out " + (dir_ / "missing" / "g.yaml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

TEST_F(Cli, BackendsListsBothBackends) {
  const Result r = run("backends");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("native "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("box2d "), std::string::npos) << r.out;
}

TEST_F(Cli, PluginsListsEveryKindAndFindsPluginDirectories) {
  const Result r = run("plugins");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"native ", "box2d ", "grn ", "waveform ", "chemotaxis ", "locomotion "})
    EXPECT_NE(r.out.find(name), std::string::npos) << name << r.out;
  EXPECT_EQ(r.out.find("distance"), std::string::npos);
  const std::string examples = fs::path(ANIMAT_BINARY).parent_path() / "plugin_examples";
  const Result env = run("plugins", "ANIMAT_PLUGIN_PATH=" + examples);
  EXPECT_NE(env.out.find("distance    task"), std::string::npos) << env.out;
  // An experiment's plugin_dirs may name its task; validate does not load them to check it.
  const fs::path e = write("e.yaml",
                           "format: animat-experiment\nversion: 1\ntask: distance\n"
                           "plugin_dirs: [" +
                               examples + "]\n");
  const Result named = run("validate " + e.string());
  EXPECT_EQ(named.code, 0) << named.err;
  EXPECT_NE(named.out.find("task 'distance' is in none of the default plugin directories"),
            std::string::npos)
      << named.out;
  const fs::path no = write("no.yaml", "format: animat-experiment\nversion: 1\ntask: distance\n");
  const Result v = run("validate " + no.string());
  EXPECT_EQ(v.code, 2);
  EXPECT_NE(v.err.find(no.string() + ":3:7: task: unknown task 'distance'"), std::string::npos)
      << v.err;
}

// CI runs the quick mode and checks the output is well formed, never its timing.
TEST_F(Cli, BenchStabilityQuickWritesAWellFormedGrid) {
  const fs::path csv = dir_ / "stability.csv";
  const Result r = run(std::string("bench stability --quick --adult ") + ANIMAT_SOURCE_DIR +
                       "/experiments/crossval_pulsating.yaml --embryo " + ANIMAT_SOURCE_DIR +
                       "/experiments/crossval_embryo.yaml --csv " + csv.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("largest_stable_h"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("crashed"), std::string::npos) << r.out;
  const std::string text = csv_body(slurp(csv));
  EXPECT_EQ(lines(text), 1 + 2 * 2 * 4 * 3);  // header, scenes x stiffness x methods x steps
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) EXPECT_EQ(std::count(line.begin(), line.end(), ','), 8) << line;
}

TEST_F(Cli, BenchPrecisionQuickWritesCsvAndSvg) {
  const fs::path csv = dir_ / "precision.csv", svg = dir_ / "precision.svg";
  const Result r =
      run(std::string("bench precision --quick --scene ") + ANIMAT_SOURCE_DIR +
          "/experiments/crossval_pulsating.yaml --genome-scene " + ANIMAT_SOURCE_DIR +
          "/experiments/crossval_embryo.yaml --csv " + csv.string() + " --svg " + svg.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Pareto"), std::string::npos) << r.out;
  EXPECT_EQ(lines(csv_body(slurp(csv))), 1 + 4);  // header and the four quick methods
  const std::string plot = slurp(svg);
  EXPECT_EQ(plot.rfind("<svg", 0), 0u);
  EXPECT_NE(plot.find("</svg>"), std::string::npos);
  EXPECT_EQ(std::count(plot.begin(), plot.end(), '\n') > 10, true);
  EXPECT_NE(plot.find("<circle"), std::string::npos);
}

// The shipped checkpoint found from any folder, one generation resumed in memory: the report's
// form and nothing written, never its timing.
TEST_F(Cli, BenchEvolutionReportsEvaluationsPerSecondOfTheShippedCheckpoint) {
  const Result r = run("bench evolution --generations 1", "cd " + dir_.string() + " &&");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::regex report(
      "bench evolution: .*/bench/data/chemotaxis_seed1/checkpoint_000250\\.yaml \\(generation "
      "250, 60 individuals\\), 1 generation, 1 thread\n"
      "repeat 1: [0-9]+ evaluations in 1 generation, [0-9.]+ s: [0-9.]+ evaluations/s, [0-9.]+ "
      "per thread\n"
      "median of 1: [0-9.]+ evaluations/s per thread, [0-9.]+ in total \\(1 thread\\)\n");
  EXPECT_TRUE(std::regex_match(r.out, report)) << r.out;
  EXPECT_EQ(tree(dir_).size(), 2u);  // the fixture's out and err alone
}

TEST_F(Cli, PlotWritesTheFitnessChartOfARunDirectory) {
  const fs::path run_dir = dir_ / "run", svg = dir_ / "fitness.svg";
  fs::create_directories(run_dir);
  std::ofstream(run_dir / "generations.csv")
      << "generation,best_fitness,mean_fitness,median_fitness\n0,1,0.5,0.4\n1,2,1,0.9\n";
  std::ofstream(run_dir / "experiment.yaml")
      << "format: animat-experiment\nversion: 1\nname: plotted\n";
  const Result r = run("plot " + run_dir.string() + " --svg " + svg.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string plot = slurp(svg);
  EXPECT_EQ(plot.rfind("<svg", 0), 0u);
  EXPECT_NE(plot.find("(plotted)"), std::string::npos);
  EXPECT_NE(plot.find(">median<"), std::string::npos);
  EXPECT_NE(plot.find(">best so far<"), std::string::npos);
}

TEST_F(Cli, PlotOfAMissingRunDirectoryExitsTwoAndWritesNothing) {
  const fs::path svg = dir_ / "fitness.svg", gone = dir_ / "no_such_run";
  const Result r = run("plot " + gone.string() + " --svg " + svg.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(gone.string() + ": no such run directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(svg));
  // An existing output is left as it was.
  write("fitness.svg", "old");
  EXPECT_EQ(run("plot " + gone.string() + " --svg " + svg.string()).code, 2);
  EXPECT_EQ(slurp(svg), "old");
}

const std::string kEmbryo = ANIMAT_SOURCE_DIR "/experiments/genomes/embryo_1015.yaml";

TEST_F(Cli, ReplayOfAnEvolvedChampionReproducesItsRecordedFitness) {
  const fs::path run_dir = dir_ / "run", html = dir_ / "replay.html";
  ASSERT_EQ(run("evolve --generations 2 --out " + run_dir.string()).code, 0);
  const Result r =
      run("replay " + (run_dir / "champion.yaml").string() + " --html " + html.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(": identical)"), std::string::npos) << r.out;
  const std::string page = slurp(html);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("{\"format\":\"animat-replay\",\"version\":1,"), std::string::npos);
  EXPECT_EQ(page.find("/*ANIMAT_REPLAY_DATA*/"), std::string::npos);
  // Another experiment: the recorded fitness does not apply, and the replay says so.
  const Result other = run("replay " + (run_dir / "champion.yaml").string() +
                           " --set tests.food_steps=100 --html " + html.string());
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_NE(other.err.find("was evolved under another experiment"), std::string::npos);
  EXPECT_EQ(other.out.find("recorded"), std::string::npos) << other.out;
}

// Each shipped chemotactic champion names the experiment it was evolved under, and a plain
// `animat assay FILE` (the paper's geometry, 40 placements) replays its recorded fitness and
// calls it chemotactic; the seed-8 spinner of the earlier study is not.
TEST_F(Cli, ShippedChampionsKeepTheirAssayVerdicts) {
  int shipped = 0;
  for (const auto& f : fs::directory_iterator(ANIMAT_SOURCE_DIR "/experiments/genomes")) {
    const std::string name = f.path().filename().string();
    if (name.rfind("chemotactic_", 0) != 0 && name.rfind("turner_", 0) != 0) continue;
    ++shipped;
    const Result r = run("assay " + f.path().string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(" under chemotaxis "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(": identical"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(", chemotactic ("), std::string::npos) << r.out;
  }
  EXPECT_GE(shipped, 1);
  const std::string spinner = ANIMAT_SOURCE_DIR "/experiments/genomes/spinner_seed8.yaml";
  for (const char* geometry : {"", " --experiment-geometry"}) {
    const Result r = run("assay " + spinner + " --placements 20 --forage-tests 1" + geometry);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(" under chemotaxis_small "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(", not chemotactic"), std::string::npos) << r.out;
  }
}

// The perturbation keys go through --set like any other; a bad value is refused, the key named.
TEST_F(Cli, AssayTakesPerturbationsAndValidateRefusesABadOne) {
  const std::string turner = ANIMAT_SOURCE_DIR "/experiments/genomes/turner_seed8.yaml";
  const Result cut = run("assay " + turner + " --set perturbation.exchange=false");
  ASSERT_EQ(cut.code, 0) << cut.err;
  EXPECT_NE(cut.out.find(", not chemotactic ("), std::string::npos) << cut.out;
  const Result surface = run("assay " + turner + " --set perturbation.sensing=surface");
  ASSERT_EQ(surface.code, 0) << surface.err;
  EXPECT_NE(surface.out.find(" under chemotaxis "), std::string::npos) << surface.out;
  const Result set = run("assay " + turner + " --set perturbation.sensing=inside");
  EXPECT_EQ(set.code, 2);
  EXPECT_EQ(lines(set.err), 1) << set.err;
  EXPECT_NE(set.err.find("perturbation.sensing"), std::string::npos) << set.err;
  const fs::path bad = write("p.yaml", kHeader + "perturbation:\n  sensing: inside\n");
  const Result v = run("validate " + bad.string());
  EXPECT_EQ(v.code, 2);
  EXPECT_EQ(lines(v.err), 1) << v.err;
  EXPECT_NE(v.err.find(bad.string() + ":4:12: perturbation.sensing"), std::string::npos) << v.err;
}

TEST_F(Cli, ReplayWithoutAUsableOutputExitsTwoAndWritesNothing) {
  const fs::path out = dir_ / "frames";
  for (const std::string& args : {std::string(""), std::string(" --svg-frames 0,10"),
                                  " --svg-frames 0,10 --phase 'test 9' --out " + out.string(),
                                  " --svg-frames 3 --stride 10 --out " + out.string(),
                                  " --html " + (dir_ / "no_such_folder" / "r.html").string(),
                                  std::string(" --svg-frames 0 --out /proc/no_such_folder")}) {
    const Result r = run("replay " + kEmbryo + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST_F(Cli, ReplaySvgFramesWritesAPicturePerStepAndAStrip) {
  const fs::path out = dir_ / "frames";
  const Result r =
      run("replay " + kEmbryo + " --svg-frames 0,7,20 --phase 'test 1' --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"test_1_step_0.svg", "test_1_step_7.svg", "test_1_step_20.svg"}) {
    const std::string svg = slurp(out / f);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u) << f;
    EXPECT_NE(svg.find("test 1, step"), std::string::npos) << f;
  }
  const std::string strip = slurp(out / "test_1_strip.svg");
  for (const char* label : {"test 1, step 0<", "test 1, step 7<", "test 1, step 20<"})
    EXPECT_NE(strip.find(label), std::string::npos) << label;
}

TEST_F(Cli, AnalyzeWritesFigures7And8AsSvgAndCsv) {
  const fs::path out = dir_ / "analysis";
  const Result r =
      run("analyze " + kEmbryo + " --free-steps 200 --average-steps 50 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string cells = csv_body(slurp(out / "activation_change.csv"));
  EXPECT_EQ(cells.rfind("cell,x,y,front,left,right,front_minus_left,front_minus_right\n", 0), 0u);
  EXPECT_EQ(lines(cells), 1 + 12);  // a row per cell of the quick experiment's body
  const std::string turns = csv_body(slurp(out / "turn_correlation.csv"));
  EXPECT_EQ(lines(turns), 1 + 2 * 50);
  EXPECT_EQ(slurp(out / "activation_change.svg").rfind("<svg", 0), 0u);
  EXPECT_NE(slurp(out / "turn_correlation.svg").find(">contraction<"), std::string::npos);
  const Result bad = run("analyze " + (dir_ / "none.yaml").string() + " --out " + out.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  const Result unwritable =
      run("analyze " + kEmbryo + " --free-steps 10 --average-steps 10 --out /proc/no_such_folder");
  EXPECT_EQ(unwritable.code, 2);
  EXPECT_EQ(lines(unwritable.err), 1) << unwritable.err;
}

TEST_F(Cli, DemoPrintsTheNetworkAndConcentrations) {
  const Result r = run("genome --demo --seed 3 --steps 4");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("viability check (i), input->output paths: pass"), std::string::npos);
  EXPECT_NE(r.out.find("step    4 cell 2"), std::string::npos);
}

TEST_F(Cli, DefaultExperimentValidates) {
  const Result d = run("config --defaults");
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_NE(d.out.find("spring_k: 0.5  # [force / u]"), std::string::npos);
  const Result v = run("validate " + write("d.yaml", d.out).string());
  EXPECT_EQ(v.code, 0) << v.err;
}

TEST_F(Cli, InvalidExperimentExitsTwoWithLocatedKey) {
  const fs::path bad =
      write("bad.yaml", "format: animat-experiment\nversion: 1\nphysics:\n  substeps: many\n");
  const Result v = run("validate " + bad.string());
  EXPECT_EQ(v.code, 2);
  EXPECT_EQ(lines(v.err), 1) << v.err;
  EXPECT_NE(v.err.find(bad.string() + ":4:13: physics.substeps"), std::string::npos) << v.err;
  const fs::path csv = dir_ / "cv.csv";
  const Result c = run("crossval " + bad.string() + " --csv " + csv.string());
  EXPECT_EQ(c.code, 2);
  EXPECT_FALSE(fs::exists(csv));
}

TEST_F(Cli, CrossvalWritesItsTableAndCsv) {
  const fs::path scene = write("s.yaml",
                               "format: animat-experiment\nversion: 1\nname: tiny\nscene:\n"
                               "  start: body\n  rows: [2, 1]\n  controller: waveform\n"
                               "crossval:\n  horizons: [1, 3]\n");
  const fs::path csv = dir_ / "cv.csv";
  const Result r = run("crossval " + scene.string() + " --csv " + csv.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("scene tiny: native vs box2d"), std::string::npos) << r.out;
  EXPECT_EQ(lines(csv_body(slurp(csv))),
            1 + 2 * 2);  // header, 2 horizons x (box2d, perturbed native)

  const Result set = run("crossval " + scene.string() + " --set 'crossval.horizons=[2]'");
  ASSERT_EQ(set.code, 0) << set.err;
  EXPECT_NE(set.out.find("\n       2 "), std::string::npos) << set.out;
  const Result typo = run("crossval " + scene.string() + " --set physics.spring_kk=1");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("did you mean 'physics.spring_k'"), std::string::npos) << typo.err;
}

TEST_F(Cli, EvolveKilledAtAnyMomentResumesToTheUninterruptedRun) {
  const fs::path exp = write("tiny.yaml",
                             "format: animat-experiment\nversion: 1\nname: tiny\n"
                             "development: {steps: 300, max_cells: 16}\n"
                             "tests: {locomotion_steps: 300, settle_steps: 20, food_steps: 300,"
                             " food_distance_min: 100, food_distance_max: 200}\n"
                             "fitness: {t_max: 300}\n"
                             "ga: {population: 8, elitism: 1, tournament: 3, max_generations: 6}\n"
                             "output: {checkpoint_every: 2}\n");
  const fs::path whole = dir_ / "whole";
  const auto begin = std::chrono::steady_clock::now();
  ASSERT_EQ(run("evolve " + exp.string() + " --threads 2 --out " + whole.string()).code, 0);
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count();
  int resumed = 0;
  for (const double fraction : {0.2, 0.4, 0.6, 0.8}) {
    const fs::path dir = dir_ / ("killed" + std::to_string(fraction));
    const pid_t pid = fork();
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::execl(ANIMAT_BINARY, ANIMAT_BINARY, "evolve", exp.c_str(), "--threads", "2", "--out",
              dir.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    ::usleep(static_cast<useconds_t>(fraction * us));
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    if (!fs::exists(dir / "experiment.yaml")) continue;  // killed before it began
    const Result r = run("evolve --resume " + dir.string());
    ASSERT_EQ(r.code, 0) << r.err;
    resumed += slurp(dir / "evolve.log").find("resumed at generation") != std::string::npos;
    EXPECT_EQ(unsessioned(slurp(dir / "champion.yaml")),
              unsessioned(slurp(whole / "champion.yaml")))
        << fraction;
    EXPECT_EQ(untimed(slurp(dir / "generations.csv")), untimed(slurp(whole / "generations.csv")))
        << fraction;
    EXPECT_EQ(slurp(dir / "hall_of_fame.yaml"), slurp(whole / "hall_of_fame.yaml")) << fraction;
    EXPECT_EQ(unsessioned(slurp(dir / "best.yaml")), unsessioned(slurp(whole / "best.yaml")))
        << fraction;
  }
  EXPECT_GE(resumed, 1);
  const Result done = run("evolve --resume " + whole.string());
  EXPECT_EQ(done.code, 0);
  EXPECT_NE(done.out.find("already finished"), std::string::npos) << done.out;
  const Result again = run("evolve " + exp.string() + " --out " + whole.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("run directory exists"), std::string::npos) << again.err;
}

// Every file of the malformed corpus: exit 2, one line naming the file and line:column, no
// crash, and nothing written by any command that reads experiments.
// A job array's task I (--run-index I) is run I of --runs N: same seed, same result.
TEST_F(Cli, RunIndexReproducesTheSameRunOfRuns) {
  const fs::path exp =
      write("tiny.yaml",
            "format: animat-experiment\nversion: 1\nname: tiny\n"
            "development: {steps: 200, max_cells: 12}\n"
            "tests: {locomotion_steps: 200, settle_steps: 20, food_steps: 200}\n"
            "fitness: {t_max: 200}\n"
            "ga: {population: 6, elitism: 1, tournament: 2, max_generations: 2}\n");
  const fs::path all = dir_ / "all", one = dir_ / "one";
  ASSERT_EQ(run("evolve " + exp.string() + " --runs 2 --out " + all.string()).code, 0);
  ASSERT_EQ(run("evolve " + exp.string() + " --run-index 1 --out " + one.string()).code, 0);
  const std::string c0 = unsessioned(slurp(all / "run_000" / "champion.yaml"));
  const std::string c1 = unsessioned(slurp(all / "run_001" / "champion.yaml"));
  EXPECT_FALSE(c0.empty());
  EXPECT_NE(c0, c1);  // different seeds
  EXPECT_EQ(unsessioned(slurp(one / "run_001" / "champion.yaml")), c1);
  EXPECT_NE(slurp(all / "run_001" / "experiment.yaml").find("seed: "), std::string::npos);
}

TEST_F(Cli, MalformedExperimentCorpusExitsTwoWithOneLocatedLine) {
  int n = 0;
  for (const auto& f :
       fs::directory_iterator(ANIMAT_SOURCE_DIR "/tests/engine/config/malformed_experiments")) {
    const std::string path = f.path().string();
    const Result v = run("validate " + path);
    EXPECT_EQ(v.code, 2) << path;
    EXPECT_EQ(lines(v.err), 1) << path << ": " << v.err;
    EXPECT_EQ(v.err.rfind("animat: " + path + ":", 0), 0u) << v.err;
    EXPECT_TRUE(std::regex_search(v.err, std::regex(":[0-9]+:[0-9]+: "))) << v.err;
    const fs::path out = dir_ / "run";
    const Result e = run("evolve " + path + " --out " + out.string());
    EXPECT_EQ(e.code, 2) << path;
    EXPECT_EQ(lines(e.err), 1) << path << ": " << e.err;
    EXPECT_FALSE(fs::exists(out)) << path;
    const fs::path csv = dir_ / "cv.csv";
    EXPECT_EQ(run("crossval " + path + " --csv " + csv.string()).code, 2) << path;
    EXPECT_FALSE(fs::exists(csv)) << path;
    ++n;
  }
  EXPECT_GE(n, 30);
}

}  // namespace

// Hostile cases through the real build/animat binary: links and special files under run-file
// names, genomes of every size evolution makes, non-finite fitness, text YAML gives meaning to,
// a full disk, edited checkpoints, unwritable standard output, odd numbers on the command line.
// Each ends in a clear one-line error (exit 2) or a normal run, and file trees are compared.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <regex>
#include <string>

#include "tests/engine/cli/cli_fixture.h"

namespace {

using namespace animat_test;

// The checkpoint checksum (FNV-1a of everything above its line), to forge a checkpoint that
// passes it: what an edit by hand that recomputes it looks like.
std::string with_checksum(const std::string& body) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : body) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return body + "checksum: " + hex + "\n";
}

std::string without_checksum(const std::string& text) {
  return text.substr(0, text.rfind("checksum: "));
}

class Reliability : public Cli {
 protected:
  // A finished tiny run in dir_/run.
  fs::path tiny_run() {
    const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
    const Result r = run("evolve " + exp.string() + " --out " + run_dir.string());
    EXPECT_EQ(r.code, 0) << r.err;
    return run_dir;
  }
  // Runs `args`, expecting a refusal: exit 2, one line holding `why`, the tree under dir_ as it
  // was.
  void refused(const std::string& args, const std::string& why) {
    SCOPED_TRACE(args);
    const auto before = tree(dir_);
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_TRUE(has(r.err, why)) << r.err;
    auto after = tree(dir_);
    after.erase("out"), after.erase("err");
    auto expected = before;
    expected.erase("out"), expected.erase("err");
    EXPECT_EQ(after, expected);
  }
};

TEST_F(Reliability, RunFilesAreNeverWrittenOrReadThroughLinks) {
  const fs::path run_dir = tiny_run();
  write("notes.txt", "the user's notes\n");
  const std::string exp = (dir_ / "tiny.yaml").string();
  for (const char* name : {"generations.csv", "evolve.log", "champion.yaml"}) {
    SCOPED_TRACE(name);
    const std::string kept = slurp(run_dir / name);
    fs::remove(run_dir / name);
    fs::create_symlink("../notes.txt", run_dir / name);
    refused("evolve " + exp + " --out " + run_dir.string() + " --force", "symbolic link");
    refused("evolve --resume " + run_dir.string() + " --generations 5", "symbolic link");
    fs::remove(run_dir / name);
    write("run/" + std::string(name), kept);
  }
  // A hard link: the log is appended to, so it would change the other name's file.
  fs::remove(run_dir / "evolve.log");
  fs::create_hard_link(dir_ / "notes.txt", run_dir / "evolve.log");
  refused("evolve " + exp + " --out " + run_dir.string() + " --force", "hard link");
  refused("evolve --resume " + run_dir.string() + " --generations 5", "hard link");
  fs::remove(run_dir / "evolve.log");
  EXPECT_EQ(slurp(dir_ / "notes.txt"), "the user's notes\n");
  // The marker is rewritten in place: a hard link to it would carry the rewrite out of the run.
  fs::rename(run_dir / ".animat-run", dir_ / "marker_copy");
  fs::create_hard_link(dir_ / "marker_copy", run_dir / ".animat-run");
  refused("evolve " + exp + " --out " + run_dir.string() + " --force", "hard link");
  refused("evolve --resume " + run_dir.string() + " --generations 5", "hard link");
  fs::remove(run_dir / ".animat-run");
  fs::rename(dir_ / "marker_copy", run_dir / ".animat-run");
  // Nor is a run replaced through a link to its folder.
  fs::create_directory_symlink("run", dir_ / "runlink");
  refused("evolve " + exp + " --out " + (dir_ / "runlink").string() + " --force", "symbolic link");
  // A link named experiment.yaml is not read either.
  fs::rename(run_dir / "experiment.yaml", dir_ / "experiment_copy.yaml");
  fs::create_symlink("../experiment_copy.yaml", run_dir / "experiment.yaml");
  refused("evolve --resume " + run_dir.string(), "symbolic link");
}

TEST_F(Reliability, AFifoUnderARunFileNameIsRefusedWithoutWaiting) {
  const fs::path run_dir = tiny_run();
  fs::remove(run_dir / "evolve.log");
  ASSERT_EQ(::mkfifo((run_dir / "evolve.log").c_str(), 0644), 0);
  const auto before = tree(run_dir);
  const Result r = run("evolve --resume " + run_dir.string() + " --generations 5", "timeout 60");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "not a regular file")) << r.err;
  EXPECT_EQ(tree(run_dir), before);
}

// Random genomes of 400 units have more than 1,600 elements: every reader takes them.
TEST_F(Reliability, EveryGenomeEvolutionWritesIsReadBack) {
  const fs::path exp = write("big.yaml", kTiny), run_dir = dir_ / "run";
  const Result r = run("evolve " + exp.string() + " --out " + run_dir.string() +
                       " --set ga.random_genome.units=400");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string champion = slurp(run_dir / "champion.yaml");
  std::size_t elements = 0;
  for (std::size_t at = champion.find("- {type"); at != std::string::npos;
       at = champion.find("- {type", at + 1))
    ++elements;
  EXPECT_GT(elements, 1000u);
  const Result replay = run("replay " + (run_dir / "champion.yaml").string() + " --html " +
                            (dir_ / "r.html").string());
  EXPECT_EQ(replay.code, 0) << replay.err;
  EXPECT_TRUE(has(replay.out, "identical")) << replay.out;
  const Result resumed = run("evolve --resume " + run_dir.string() + " --generations 4");
  EXPECT_EQ(resumed.code, 0) << resumed.err;
}

TEST_F(Reliability, ANonFiniteFitnessEndsTheRunBeforeAnythingIsWritten) {
  const fs::path exp = write("tiny.yaml", kTiny);
  refused("evolve " + exp.string() + " --out " + (dir_ / "run").string() +
              " --set fitness.s_r=1e300 --set fitness.t_max=1e-9",
          "not a finite number");
}

// A name and a project folder with '#', ':' and quotes: the run resumes, its champion replays.
TEST_F(Reliability, TextYamlGivesMeaningToRoundTripsThroughRunFiles) {
  std::string text = kTiny;
  text.replace(text.find("name: tiny"), 10, "name: 'a # b: \"c\"'");
  const fs::path exp = write("proj #2/tiny.yaml", text), run_dir = dir_ / "proj #2" / "run";
  const std::string q = "'" + exp.string() + "'", rq = "'" + run_dir.string() + "'";
  ASSERT_EQ(run("evolve " + q + " --out " + rq).code, 0);
  const Result resumed = run("evolve --resume " + rq + " --generations 4");
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  const Result replay = run("replay '" + (run_dir / "champion.yaml").string() + "' --html '" +
                            (dir_ / "r.html").string() + "'");
  EXPECT_EQ(replay.code, 0) << replay.err;
  EXPECT_TRUE(has(replay.out, "a # b: \"c\"")) << replay.out;
  EXPECT_TRUE(has(replay.out, "identical")) << replay.out;
}

// A disk that takes no byte (ulimit -f 0), or only a few: the start fails with a message (the
// program ignores SIGXFSZ; the shell does not) and leaves no folder that neither --resume nor a
// new run would accept.
TEST_F(Reliability, AStartOnAFullDiskLeavesNothing) {
  const fs::path exp = write("tiny.yaml", kTiny);
  for (const int blocks : {0, 1}) {
    SCOPED_TRACE(blocks);
    const auto before = tree(dir_);
    const std::string cmd = "(ulimit -f " + std::to_string(blocks) + "; exec " + ANIMAT_BINARY +
                            " evolve " + exp.string() + " --out " +
                            (dir_ / "runs" / "run").string() + ") 2>&1 | cat >" +
                            (dir_ / "err").string();
    const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
    EXPECT_TRUE(WIFEXITED(status));
    const std::string err = slurp(dir_ / "err");
    EXPECT_TRUE(has(err, "File too large")) << err;
    EXPECT_FALSE(fs::exists(dir_ / "runs")) << err;
    auto after = tree(dir_);
    after.erase("err");
    auto expected = before;
    expected.erase("err");
    EXPECT_EQ(after, expected);
  }
}

// Any command's output over `ulimit -f`: one line naming the file, exit code 2, and no
// temporary or partial file left.
TEST_F(Reliability, AnOutputOverTheFileSizeLimitIsAnError) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  const std::string genome = ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed6.yaml";
  const std::string cmd = "(ulimit -f 16; exec " + std::string(ANIMAT_BINARY) + " replay " +
                          genome + " --stride 50 --html " + (out / "r.html").string() + ") 2>" +
                          (dir_ / "err").string();
  const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = slurp(dir_ / "err");
  EXPECT_TRUE(has(err, "r.html") && has(err, "File too large")) << err;
  EXPECT_TRUE(fs::is_empty(out));
}

// Checkpoints edited with a recomputed checksum, or relabelled to the version without one, are
// refused before they can crash the run or make it endless.
TEST_F(Reliability, AnEditedCheckpointIsCheckedAgainstTheExperiment) {
  const fs::path run_dir = tiny_run();
  const fs::path last = run_dir / "checkpoint_000003.yaml";
  const std::string original = slurp(last);
  const std::string body = without_checksum(original);
  // The population cut to its first individual (shorter than ga.population; elitism 1 of 6).
  const std::size_t second = body.find("\n  - ", body.find("population:\n  - ") + 16);
  const std::size_t csv = body.find("generations_csv:");
  ASSERT_NE(second, std::string::npos);
  const std::string shorter = body.substr(0, second + 1) + body.substr(csv);
  const std::string endless =
      std::regex_replace(body, std::regex("\ngeneration: 3\n"), "\ngeneration: 2147483647\n");
  const std::string beyond =
      std::regex_replace(body, std::regex("\ngeneration: 3\n"), "\ngeneration: 9999999999\n");
  const std::string relabelled =
      std::regex_replace(original, std::regex("\nversion: 3\n"), "\nversion: 2\n");
  for (const auto& [edited, why] :
       {std::pair{with_checksum(shorter), "population"},
        std::pair{with_checksum(endless), "generation"},
        std::pair{with_checksum(beyond), "generation"}, std::pair{relabelled, "version"}}) {
    SCOPED_TRACE(why);
    fs::remove(run_dir / "checkpoint_000002.yaml");
    write("run/checkpoint_000003.yaml", edited);
    refused("evolve --resume " + run_dir.string() + " --generations 5", why);
  }
}

// Everything a checkpoint carries is checked before the run folder changes: a bad hall-of-fame
// block makes the resume take the checkpoint before it, and with none left it changes nothing.
TEST_F(Reliability, ABadHallOfFameInACheckpointIsFoundBeforeAnythingChanges) {
  const fs::path run_dir = tiny_run();
  const auto damaged = [&](const std::string& name) {
    const std::string body = without_checksum(slurp(run_dir / name));
    const std::size_t entry = body.find("- {generation: ", body.find("hall_of_fame:"));
    EXPECT_NE(entry, std::string::npos);
    std::string edited = body;
    edited.replace(entry, 15, "- {generation: -3");
    write("run/" + name, with_checksum(edited));
  };
  const fs::path saved = dir_ / "saved";
  fs::copy(run_dir, saved, fs::copy_options::recursive);
  damaged("checkpoint_000002.yaml");
  damaged("checkpoint_000003.yaml");
  refused("evolve --resume " + run_dir.string() + " --generations 5", "hall_of_fame");
  // Only the newest damaged: the resume goes on from the one before, as a run from there would.
  fs::remove_all(run_dir);
  fs::copy(saved, run_dir, fs::copy_options::recursive);
  damaged("checkpoint_000003.yaml");
  const Result r = run("evolve --resume " + run_dir.string() + " --generations 5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(slurp(run_dir / "evolve.log"), "resumed at generation 2")) << r.err;
  EXPECT_TRUE(has(slurp(run_dir / "evolve.log"), "checkpoint_000003.yaml: hall_of_fame"));
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(run("evolve " + (dir_ / "tiny.yaml").string() + " --out " + whole.string() +
                " --set ga.max_generations=5")
                .code,
            0);
  EXPECT_EQ(untimed(slurp(run_dir / "generations.csv")), untimed(slurp(whole / "generations.csv")));
  EXPECT_EQ(slurp(run_dir / "hall_of_fame.yaml"), slurp(whole / "hall_of_fame.yaml"));
}

// What a run writes, its readers take: an experiment whose experiment.yaml (every key, lists
// spaced out) would pass the size limit of an experiment file is refused before any work, and
// the largest one that is not runs and resumes.
TEST_F(Reliability, TheLargestExperimentARunWritesIsReadBack) {
  const auto experiment = [&](int horizons) {
    std::string list;
    for (int h = 1; h <= horizons; ++h) {
      if (h > 1) list += ',';
      list += std::to_string(h);
    }
    return write("big.yaml", kTiny + "crossval: {horizons: [" + list + "]}\n");
  };
  // Just below the limit as written by hand, above it as a run writes it.
  int n = 160000;
  while (fs::file_size(experiment(n)) > 1000000) n -= 1000;
  refused("evolve " + experiment(n).string() + " --out " + (dir_ / "run").string(),
          "crossval.horizons: written out with every key");
  const Result over = run("validate " + experiment(n).string());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(over.err, m, std::regex("experiment is ([0-9]+) bytes")))
      << over.err;
  // Each horizon of n or more digits takes n + 2 bytes written ("N, ").
  long excess = std::stol(m[1]) - (1 << 20);
  while (excess > 0) excess -= static_cast<long>(std::to_string(n--).size()) + 2;
  EXPECT_EQ(run("validate " + experiment(n + 1).string()).code, 2);
  ASSERT_EQ(run("validate " + experiment(n).string()).code, 0);
  const fs::path run_dir = dir_ / "run";
  ASSERT_EQ(run("evolve " + experiment(n).string() + " --out " + run_dir.string()).code, 0);
  EXPECT_LE(fs::file_size(run_dir / "experiment.yaml"), std::uintmax_t{1} << 20);
  const Result resumed = run("evolve --resume " + run_dir.string() + " --generations 4");
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(run("assay " + (run_dir / "champion.yaml").string() + " --placements 2").code, 0);
}

TEST_F(Reliability, UnwritableStandardOutputIsAnError) {
  for (const std::string& args : {std::string("genome --random --seed 1"), std::string("plugins"),
                                  std::string("config --defaults")}) {
    SCOPED_TRACE(args);
    const std::string cmd =
        std::string(ANIMAT_BINARY) + " " + args + " >/dev/full 2>" + (dir_ / "err").string();
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    const std::string err = slurp(dir_ / "err");
    EXPECT_TRUE(has(err, "standard output")) << err;
  }
}

TEST_F(Reliability, NumbersOnTheCommandLineAreFiniteAndUnsignedOnesHaveNoSign) {
  const std::string g = ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed6.yaml";
  refused("assay " + g + " --min-reach nan", "not a finite decimal number");
  refused("assay " + g + " --min-lengths 0x1p-2", "not a finite decimal number");
  refused("genome --random --seed 18446744073709551616", "above 2^64 - 1");
  refused("assay " + g + " --eval-seed 99999999999999999999", "above 2^64 - 1");
  refused("assay " + g + " --min-travel inf", "inf");  // its range check may speak first
  refused("assay " + g + " --seed -1", "0 or more");
  refused("assay " + g + " --eval-seed -1", "0 or more");
  refused("genome --random --seed -1", "0 or more");
  refused("genome --random --index -1", "0 or more");
  refused("evolve --threads 0x10", "decimal");
  // An empty output path is not "no output".
  refused("evolve " + write("t.yaml", kTiny).string() + " --out ''", "an empty path");
  refused("assay " + g + " --csv ''", "an empty path");
  refused("genome --random -o ''", "an empty path");
  // Decimal, whatever the leading zeros: 010 is ten.
  EXPECT_EQ(run("genome --random --index 010").out, run("genome --random --index 10").out);
}

TEST_F(Reliability, BadExperimentsAreRefusedBeforeAnyWork) {
  const std::string tiny = kTiny;
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = tiny;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  // The name cannot put the default run folder outside runs/.
  refused("evolve " + write("a.yaml", with("name: tiny", "name: \"../../x\"")).string(),
          "cannot name a run folder");
  refused("validate " + write("b.yaml", tiny + "---\nname: other\n").string(), "YAML documents");
  refused("validate " + write("c.yaml", tiny + "crossval: {horizons: []}\n").string(), "empty");
  refused("validate " + write("d.yaml", tiny + "scene: {start: body, body: none.yaml}\n").string(),
          "no such file");
  ASSERT_EQ(::mkfifo((dir_ / "fifo.yaml").c_str(), 0644), 0);
  refused("validate " + write("e.yaml", tiny + "scene: {start: body, body: fifo.yaml}\n").string(),
          "not a regular file");
  // Output paths are checked before the work: nothing is computed for a folder that is missing.
  const std::string exp = ANIMAT_SOURCE_DIR "/experiments/crossval_pulsating.yaml";
  refused("crossval " + exp + " --csv " + (dir_ / "missing" / "x.csv").string(), "does not exist");
  refused("assay " ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed6.yaml --csv " +
              dir_.string(),
          "is a folder");
  refused("evolve " + write("f.yaml", tiny).string() + " --out " +
              (write("afile", "x") / "run").string(),
          "not a folder");
  refused("plot " + dir_.string() + " --svg " + (dir_ / "missing" / "f.svg").string(),
          "does not exist");
}

// Clones: every fitness within a few ulps of the others. The plot ends (it once ran forever,
// eating memory) and draws them.
TEST_F(Reliability, APlotOfClonesEnds) {
  const std::string header = std::string("generation,best_fitness,mean_fitness,median_fitness,") +
                             "viable_fraction,mean_genome_size,mean_cells,evaluations,seconds," +
                             "evaluations_per_second\n";
  std::string csv = header;
  for (int g = 0; g < 5; ++g)
    csv += std::to_string(g) + ",9.6283200000000015,9.628320000000001,9.6283199999999997," +
           "1,40,20,100,1.000,100.000\n";
  write("clones/generations.csv", csv);
  const fs::path svg = dir_ / "clones.svg";
  const Result r =
      run("plot " + (dir_ / "clones").string() + " --svg " + svg.string(), "timeout 60");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(slurp(svg), "</svg>"));
}

// Values that span the whole range of a double: every coordinate drawn is a number.
TEST_F(Reliability, APlotOfTheWidestValuesDrawsNumbers) {
  std::string csv =
      "generation,best_fitness,mean_fitness,median_fitness,viable_fraction,"
      "mean_genome_size,mean_cells,evaluations,seconds,evaluations_per_second\n";
  csv += "0,1.7e308,-1.7e308,0,1,40,20,100,1.000,100.000\n";
  csv += "1,1.7e308,1.7e308,-1.7e308,1,40,20,100,1.000,100.000\n";
  write("wide/generations.csv", csv);
  const fs::path svg = dir_ / "wide.svg";
  const Result r = run("plot " + (dir_ / "wide").string() + " --svg " + svg.string());
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string text = slurp(svg);
  EXPECT_TRUE(has(text, "</svg>"));
  EXPECT_FALSE(has(text, "nan") || has(text, "inf")) << text;
}

// Files under run-file names that the run did not write: the run would overwrite them when it
// got there (and rotation would delete them), so --resume and --force refuse, changing nothing.
TEST_F(Reliability, AUserFileUnderARunFileNameIsRefused) {
  const fs::path run_dir = tiny_run();
  const std::string exp = (dir_ / "tiny.yaml").string();
  for (const char* mine : {"checkpoint_000006.yaml", "checkpoint_999999.yaml"}) {
    SCOPED_TRACE(mine);
    write("run/" + std::string(mine), "mine\n");
    refused("evolve --resume " + run_dir.string() + " --generations 6", "not written by this run");
    refused("evolve " + exp + " --out " + run_dir.string() + " --force", "not written by this run");
    fs::remove(run_dir / mine);
  }
  const Result r = run("evolve --resume " + run_dir.string() + " --generations 6");
  EXPECT_EQ(r.code, 0) << r.err;
}

// A checkpoint at ga.max_generations that is not marked finished: the resume ends there, and
// no generation past the maximum is run.
TEST_F(Reliability, ACheckpointAtTheMaximumIsNotRunFurther) {
  const fs::path run_dir = tiny_run();
  const fs::path last = run_dir / "checkpoint_000003.yaml";
  const std::string body = std::regex_replace(
      std::regex_replace(without_checksum(slurp(last)), std::regex("\nfinished: true\n"),
                         "\nfinished: false\n"),
      std::regex("\nstop_reason: \"[^\"]*\"\n"), "\nstop_reason: \"\"\n");
  ASSERT_NE(body, without_checksum(slurp(last)));
  write("run/checkpoint_000003.yaml", with_checksum(body));
  const std::string csv = slurp(run_dir / "generations.csv");
  const Result r = run("evolve --resume " + run_dir.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.out + r.err, "reached ga.max_generations = 3")) << r.out << r.err;
  EXPECT_EQ(slurp(run_dir / "generations.csv"), csv);
}

// --force on a full disk: the old run stays whole and resumable.
TEST_F(Reliability, AFailedForceLeavesTheOldRun) {
  const fs::path run_dir = tiny_run();
  const std::string exp = (dir_ / "tiny.yaml").string();
  for (const int blocks : {0, 1, 4}) {
    SCOPED_TRACE(blocks);
    const auto before = tree(run_dir);
    const std::string cmd = "(trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec " +
                            ANIMAT_BINARY + " evolve " + exp + " --out " + run_dir.string() +
                            " --force --seed 7) 2>&1 | cat >" + (dir_ / "err").string();
    const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
    EXPECT_TRUE(WIFEXITED(status));
    auto after = tree(run_dir);
    // The marker may name the new process's temporary files; the run's files are unchanged.
    after.erase(".animat-run");
    auto expected = before;
    expected.erase(".animat-run");
    EXPECT_EQ(after, expected) << slurp(dir_ / "err");
  }
  const Result r = run("evolve --resume " + run_dir.string() + " --generations 4");
  EXPECT_EQ(r.code, 0) << r.err;
}

// A closed standard output is not taken over by the next file opened (the run's marker).
TEST_F(Reliability, AClosedStandardOutputIsAnErrorAndWritesNothingElse) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
  const std::string cmd = std::string(ANIMAT_BINARY) + " evolve " + exp.string() + " --out " +
                          run_dir.string() + " >&- 2>" + (dir_ / "err").string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << slurp(dir_ / "err");
  EXPECT_TRUE(has(slurp(dir_ / "err"), "standard output")) << slurp(dir_ / "err");
  const std::string marker = slurp(run_dir / ".animat-run");
  EXPECT_FALSE(std::regex_search(marker, std::regex("best [-0-9]"))) << marker;  // no progress
  EXPECT_TRUE(has(marker, " champion.yaml ")) << marker;
  const int help = std::system((std::string(ANIMAT_BINARY) + " --help >/dev/full 2>&-").c_str());
  ASSERT_TRUE(WIFEXITED(help));
  EXPECT_EQ(WEXITSTATUS(help), 2);
}

// Every file a command writes in its output folder is checked before the work, and a folder
// through a dangling link is refused before it too.
TEST_F(Reliability, OutputFolderClashesAreRefusedBeforeAnyFileIsWritten) {
  const std::string g = kEmbryo + " --experiment " + write("scene.yaml", kScene).string();
  fs::create_directories(dir_ / "an" / "turn_correlation.svg");
  refused("analyze " + g + " --out " + (dir_ / "an").string(), "is a folder");
  fs::create_directories(dir_ / "fr" / "test_1_strip.svg");
  refused("replay " + g + " --svg-frames 0,1 --phase 'test 1' --out " + (dir_ / "fr").string(),
          "is a folder");
  refused("replay " + g + " --svg-frames 0 --out " + (dir_ / "x").string() + " --html " +
              (dir_ / "x").string(),
          "one path for a file and a folder");
  fs::create_symlink("nowhere", dir_ / "dangling");
  refused("analyze " + g + " --out " + (dir_ / "dangling" / "a").string(), "symbolic link");
  refused(
      "evolve " + write("t.yaml", kTiny).string() + " --out " + (dir_ / "dangling" / "r").string(),
      "symbolic link");
}

TEST_F(Reliability, ATruncatedPluginIsSkippedNotCrashedOn) {
  const std::string so =
      slurp(fs::path(ANIMAT_BINARY).parent_path() / "plugin_examples" / "example_task.so");
  ASSERT_GT(so.size(), 10000u);
  for (const std::size_t cut : {1000u, 4096u, 10000u})
    write("q/cut_" + std::to_string(cut) + ".so", so.substr(0, cut));
  const Result r = run("plugins", "ANIMAT_PLUGIN_PATH=" + (dir_ / "q").string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.out + r.err, "truncated")) << r.out << r.err;
  const Result v = run("validate " + write("t.yaml", kTiny).string(),
                       "ANIMAT_PLUGIN_PATH=" + (dir_ / "q").string());
  EXPECT_EQ(v.code, 0) << v.err;
}

TEST_F(Reliability, ANameTooLongForAFolderIsRefused) {
  std::string text = kTiny;
  text.replace(text.find("name: tiny"), 10, "name: " + std::string(300, 'n'));
  refused("validate " + write("long.yaml", text).string(), "at most 200 bytes");
}

}  // namespace

// What the CLI must never do, through the real build/animat binary: delete or modify anything
// outside a run directory it created, let two processes into one run, run code an experiment
// file names without consent, accept an invalid configuration from any source, replace a special
// file, or end with an uncaught exception. File trees are compared before and after.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "tests/engine/cli/cli_fixture.h"

namespace {

using namespace animat_test;

// The same, running until it is stopped.
const std::string kEndless = kHeader +
                             "name: endless\n"
                             "development: {steps: 200, max_cells: 12}\n"
                             "tests: {locomotion_steps: 200, settle_steps: 20, food_steps: 200}\n"
                             "fitness: {t_max: 200}\n"
                             "ga: {population: 6, elitism: 1, tournament: 2,"
                             " max_generations: 100000000, plateau_generations: 100000000}\n"
                             "output: {checkpoint_every: 3}\n";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string checkpoint_name(int generation) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%06d.yaml", generation);
  return name;
}

// A started `animat evolve` process, its stderr in a file.
struct Process {
  pid_t pid;
  fs::path err;
};

Process start(const std::vector<std::string>& args, const fs::path& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(null, 1);
    ::dup2(e, 2);
    std::vector<char*> argv{const_cast<char*>(ANIMAT_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(ANIMAT_BINARY, argv.data());
    _exit(127);
  }
  return {pid, err};
}

// Waits (at most a minute) until the file exists: the run has begun writing its directory.
bool wait_for(const fs::path& file) {
  for (int i = 0; i < 6000; ++i) {
    if (fs::exists(file)) return true;
    ::usleep(10000);
  }
  return false;
}

int exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// --- 1. --resume never deletes ----------------------------------------------------------

TEST_F(Cli, ResumeOfAFolderThatIsNotARunChangesNothing) {
  const fs::path p = dir_ / "p";
  write("p/experiment.yaml", slurp(ANIMAT_SOURCE_DIR "/experiments/quick.yaml"));
  write("p/README", "mine\n");
  write("p/src/main.c", "int main() {}\n");
  const auto before = tree(p);
  const Result r = run("evolve --resume " + p.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_TRUE(has(r.err, "not a run directory")) << r.err;
  EXPECT_EQ(tree(p), before);
}

TEST_F(Cli, ResumeOfAnEditedOrDamagedRunRefusesAndChangesNothing) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
  ASSERT_EQ(run("evolve " + exp.string() + " --out " + run_dir.string()).code, 0);
  const std::string original = slurp(run_dir / "experiment.yaml");
  write("run/.generations.csv.tmp.Ab12Cd", "left by a killed process");  // kept when refused
  const auto refused = [&](const std::string& why) {
    const auto before = tree(run_dir);
    const Result r = run("evolve --resume " + run_dir.string());
    EXPECT_EQ(r.code, 2) << why;
    EXPECT_EQ(lines(r.err), 1) << why << ": " << r.err;
    EXPECT_EQ(tree(run_dir), before) << why;
    return r.err;
  };
  // max_generations raised by hand: refused, pointing at --generations.
  write("run/experiment.yaml", replaced(original, "max_generations: 3 ", "max_generations: 5 "));
  const std::string edited = refused("edited");
  EXPECT_TRUE(has(edited, "--generations")) << edited;
  // Truncated to its header: still a valid experiment (all defaults), but not this run's.
  write("run/experiment.yaml", kHeader);
  EXPECT_TRUE(has(refused("truncated"), "another experiment"));
  // Every checkpoint damaged.
  write("run/experiment.yaml", original);
  for (const auto& f : fs::directory_iterator(run_dir))
    if (f.path().filename().string().rfind("checkpoint_", 0) == 0)
      write("run/" + f.path().filename().string(), "format: animat-checkpoint\nversion: 3\n");
  EXPECT_TRUE(has(refused("damaged"), "no usable checkpoint"));
}

TEST_F(Cli, ResumeWithGenerationsRunsAFinishedRunFurther) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run", ref = dir_ / "ref";
  ASSERT_EQ(run("evolve " + exp.string() + " --out " + run_dir.string()).code, 0);
  const Result r = run("evolve --resume " + run_dir.string() + " --generations 5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "ga.max_generations 3 -> 5")) << r.err;
  EXPECT_TRUE(has(slurp(run_dir / "evolve.log"), "ga.max_generations 3 -> 5"));
  ASSERT_EQ(run("evolve " + exp.string() + " --generations 5 --out " + ref.string()).code, 0);
  EXPECT_EQ(unsessioned(slurp(run_dir / "champion.yaml")),
            unsessioned(slurp(ref / "champion.yaml")));
  EXPECT_EQ(untimed(slurp(run_dir / "generations.csv")), untimed(slurp(ref / "generations.csv")));
  EXPECT_EQ(slurp(run_dir / "experiment.yaml"), slurp(ref / "experiment.yaml"));
  // Not below the generation reached.
  const auto before = tree(run_dir);
  const Result back = run("evolve --resume " + run_dir.string() + " --generations 4");
  EXPECT_EQ(back.code, 2);
  EXPECT_TRUE(has(back.err, "has reached generation 5")) << back.err;
  EXPECT_EQ(tree(run_dir), before);
}

// --- 2. --force replaces only a run directory, once the new run begins ------------------

TEST_F(Cli, ForceReplacesOnlyARunDirectoryAndOnlyOnceTheNewRunBegins) {
  const fs::path exp = write("tiny.yaml", kTiny);
  const fs::path file = write("keep/notes.txt", "my notes\n");
  write("thesis/thesis.tex", "\\documentclass{book}\n");
  const fs::path keep = dir_ / "keep", thesis = dir_ / "thesis";
  const auto before_keep = tree(keep), before_thesis = tree(thesis);
  for (const fs::path& out : {file, thesis}) {
    const Result r = run("evolve " + exp.string() + " --force --out " + out.string());
    EXPECT_EQ(r.code, 2) << out;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_TRUE(has(r.err, "is not a run directory")) << r.err;
  }
  EXPECT_EQ(tree(keep), before_keep);
  EXPECT_EQ(tree(thesis), before_thesis);

  // A failing check (no viable seed genome) leaves the old run as it was.
  const fs::path run_dir = dir_ / "run";
  ASSERT_EQ(run("evolve " + exp.string() + " --out " + run_dir.string() + "/").code, 0);
  write("run/mine.txt", "not a run file\n");
  const auto before = tree(run_dir);
  const Result bad = run("evolve " + exp.string() + " --force --out " + run_dir.string() +
                         " --set ga.seed_trials=1 --set tests.min_cells=32");
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(has(bad.err, "animat: --set: ga.seed_trials: no viable seed genome")) << bad.err;
  EXPECT_EQ(tree(run_dir), before);
  // A run that begins replaces the run files, and only those.
  const Result ok =
      run("evolve " + exp.string() + " --force --generations 2 --out " + run_dir.string());
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(slurp(run_dir / "mine.txt"), "not a run file\n");
  EXPECT_TRUE(has(slurp(run_dir / "experiment.yaml"), "max_generations: 2 "));
  EXPECT_FALSE(fs::exists(run_dir / "checkpoint_000003.yaml"));  // of the replaced run
}

// Waits (at most a minute) until the file has more than `n` lines: the run went on.
bool wait_for_lines(const fs::path& file, int n) {
  for (int i = 0; i < 6000; ++i) {
    if (lines(slurp(file)) > n) return true;
    ::usleep(10000);
  }
  return false;
}

// A run works inside the folder it locked: renaming it while it runs, with a link to another
// run put under its old name, or re-pointing a link above it, changes nothing outside it, and
// the run goes on (and resumes) in its folder under the new name.
TEST_F(Cli, ARunFolderRenamedOrLinkedOverWhileItRunsKeepsItsFilesInside) {
  const fs::path endless = write("endless.yaml", kEndless), tiny = write("tiny.yaml", kTiny);
  ASSERT_EQ(run("evolve " + tiny.string() + " --out " + (dir_ / "other").string()).code, 0);
  fs::create_directories(dir_ / "v1");
  fs::create_directories(dir_ / "v2");
  fs::copy(dir_ / "other", dir_ / "v2" / "run", fs::copy_options::recursive);
  fs::create_directory_symlink("v1", dir_ / "runs");
  const auto other = tree(dir_ / "other"), v2 = tree(dir_ / "v2");
  struct Case {
    fs::path out, moved;
    std::function<void()> swap;
  };
  const std::vector<Case> cases{{dir_ / "a" / "run", dir_ / "a" / "moved",
                                 [&] {
                                   fs::rename(dir_ / "a" / "run", dir_ / "a" / "moved");
                                   fs::create_directory_symlink("../other", dir_ / "a" / "run");
                                 }},
                                {dir_ / "runs" / "run", dir_ / "v1" / "run", [&] {
                                   fs::remove(dir_ / "runs");
                                   fs::create_directory_symlink("v2", dir_ / "runs");
                                 }}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.out.string());
    const Process a = start({"evolve", endless.string(), "--threads", "1", "--out", c.out.string()},
                            dir_ / "a.err");
    ASSERT_TRUE(wait_for(c.out / "generations.csv"));
    ::kill(a.pid, SIGSTOP);
    const int rows = lines(slurp(c.out / "generations.csv"));
    c.swap();
    ::kill(a.pid, SIGCONT);
    // Two checkpoints later it is still writing in the folder it locked.
    EXPECT_TRUE(wait_for_lines(c.moved / "generations.csv", rows + 6));
    ::kill(a.pid, SIGTERM);
    EXPECT_EQ(exit_code(a.pid), 128 + SIGTERM) << slurp(dir_ / "a.err");
    EXPECT_TRUE(tree(dir_ / "other") == other) << "the other run was changed";
    EXPECT_TRUE(tree(dir_ / "v2") == v2) << "the run behind the re-pointed link was changed";
    EXPECT_TRUE(has(slurp(c.moved / "evolve.log"), "interrupted by SIGTERM after generation"));
    const Process b = start({"evolve", "--resume", c.moved.string()}, dir_ / "b.err");
    const int done = lines(slurp(c.moved / "generations.csv"));
    EXPECT_TRUE(wait_for_lines(c.moved / "generations.csv", done + 1)) << slurp(dir_ / "b.err");
    ::kill(b.pid, SIGTERM);
    EXPECT_EQ(exit_code(b.pid), 128 + SIGTERM) << slurp(dir_ / "b.err");
    EXPECT_TRUE(has(slurp(c.moved / "evolve.log"), "resumed at generation"));
  }
}

// --- 3. one process per run directory; 10. signals --------------------------------------

TEST_F(Cli, ASecondProcessIsRefusedAndSigtermStopsWithACheckpoint) {
  const fs::path exp = write("endless.yaml", kEndless), run_dir = dir_ / "run";
  const Process a =
      start({"evolve", exp.string(), "--threads", "1", "--out", run_dir.string()}, dir_ / "a.err");
  ASSERT_TRUE(wait_for(run_dir / "generations.csv"));
  const Result force = run("evolve " + exp.string() + " --force --out " + run_dir.string());
  EXPECT_EQ(force.code, 2);
  EXPECT_EQ(lines(force.err), 1) << force.err;
  EXPECT_TRUE(has(force.err, "in use by another animat process")) << force.err;
  const Result resume = run("evolve --resume " + run_dir.string());
  EXPECT_EQ(resume.code, 2);
  EXPECT_TRUE(has(resume.err, "in use by another animat process")) << resume.err;

  ::kill(a.pid, SIGTERM);
  EXPECT_EQ(exit_code(a.pid), 128 + SIGTERM);
  const std::string err = slurp(a.err);
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(err, m, std::regex("interrupted by SIGTERM after generation ([0-9]+)")))
      << err;
  const int g = std::stoi(m[1]);
  EXPECT_TRUE(has(err, "evolve --resume " + run_dir.string())) << err;
  EXPECT_TRUE(fs::exists(run_dir / checkpoint_name(g))) << err;
  EXPECT_TRUE(has(slurp(run_dir / "evolve.log"), "interrupted by SIGTERM after generation"));

  // The lock went with the process: the run continues to where an uninterrupted one is.
  const std::string to = std::to_string(g + 2);
  const Result more = run("evolve --resume " + run_dir.string() + " --generations " + to);
  ASSERT_EQ(more.code, 0) << more.err;
  const fs::path ref = dir_ / "ref";
  ASSERT_EQ(run("evolve " + exp.string() + " --generations " + to + " --out " + ref.string()).code,
            0);
  EXPECT_EQ(unsessioned(slurp(run_dir / "champion.yaml")),
            unsessioned(slurp(ref / "champion.yaml")));
  EXPECT_EQ(untimed(slurp(run_dir / "generations.csv")), untimed(slurp(ref / "generations.csv")));
}

TEST_F(Cli, SigintStopsEvolveWithExitCode130) {
  const fs::path exp = write("endless.yaml", kEndless), run_dir = dir_ / "run";
  const Process a = start({"evolve", exp.string(), "--out", run_dir.string()}, dir_ / "a.err");
  ASSERT_TRUE(wait_for(run_dir / "generations.csv"));
  ::kill(a.pid, SIGINT);
  EXPECT_EQ(exit_code(a.pid), 128 + SIGINT);
  EXPECT_TRUE(has(slurp(a.err), "interrupted by SIGINT")) << slurp(a.err);
  EXPECT_TRUE(has(slurp(a.err), "--resume")) << slurp(a.err);
}

// The signal dispositions of a running command, from /proc: bit s - 1 of each mask is signal s.
std::uint64_t signal_mask(pid_t pid, const std::string& field) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(field + ":", 0) == 0)
      return std::stoull(line.substr(field.size() + 1), nullptr, 16);
  return 0;
}

// Every catchable signal whose default action ends the process is caught, so that the
// temporary file of a write under way is removed (the removal mid-write itself:
// AtomicFile.PendingTemporaryFilesAreRemovedMidWrite), and the process still ends by that
// signal; SIGXFSZ is ignored, so an output over `ulimit -f` is a write error, not a kill.
TEST_F(Cli, EverySignalThatEndsTheProcessIsCaughtAndSigxfszIgnored) {
  const fs::path exp = write("endless.yaml", kEndless), run_dir = dir_ / "run";
  std::vector<int> ending{SIGINT,  SIGTERM,   SIGHUP,  SIGPIPE, SIGQUIT, SIGUSR1,  SIGUSR2,
                          SIGALRM, SIGVTALRM, SIGPROF, SIGXCPU, SIGPOLL, SIGABRT,  SIGSEGV,
                          SIGBUS,  SIGFPE,    SIGILL,  SIGTRAP, SIGSYS,  SIGSTKFLT};
  for (int sig = SIGRTMIN; sig <= SIGRTMAX; ++sig) ending.push_back(sig);
  for (const int sig : {SIGUSR1, SIGALRM, SIGXCPU}) {
    SCOPED_TRACE(sig);
    const Process a = start({"evolve", exp.string(), "--threads", "1", "--out", run_dir.string()},
                            dir_ / "a.err");
    ASSERT_TRUE(wait_for(run_dir / "generations.csv"));
    const std::uint64_t caught = signal_mask(a.pid, "SigCgt");
    for (const int s : ending) EXPECT_TRUE(caught >> (s - 1) & 1) << "signal " << s;
    EXPECT_TRUE(signal_mask(a.pid, "SigIgn") >> (SIGXFSZ - 1) & 1);
    ::kill(a.pid, sig);
    int status = 0;
    ::waitpid(a.pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
    for (const auto& f : fs::directory_iterator(run_dir))
      EXPECT_FALSE(has(f.path().filename().string(), ".tmp.")) << f.path();
    fs::remove_all(run_dir);
  }
}

// --- 4. code named by a file runs only with --allow-plugin-dirs ---------------------------

TEST_F(Cli, PluginDirsOfAnExperimentLoadNothingWithoutConsent) {
  const fs::path marker = dir_ / "loaded";
  const std::string env = "ANIMAT_TEST_LOADED_MARKER=" + marker.string();
  const std::string dirs = "plugin_dirs: [" + std::string(ANIMAT_MARKER_PLUGIN_DIR) + "]\n";
  const fs::path e = write("e.yaml", kHeader + dirs + kScene.substr(kHeader.size()));
  // A downloaded champion with the experiment.yaml beside it.
  write("downloaded/champion.yaml", slurp(kEmbryo));
  write("downloaded/experiment.yaml", kHeader + dirs);
  const std::string g = kEmbryo + " --experiment " + e.string();
  for (const std::string& args :
       {"evolve " + e.string() + " --out " + (dir_ / "run").string(), "crossval " + e.string(),
        "replay " + g + " --html " + (dir_ / "r.html").string(),
        "analyze " + g + " --out " + (dir_ / "a").string(),
        "replay " + (dir_ / "downloaded" / "champion.yaml").string() + " --html " +
            (dir_ / "r.html").string(),
        "bench precision --quick --genomes 0 --scene " + e.string()}) {
    const Result r = run(args, env);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex("\\.yaml:3:14: plugin_dirs: ")))
        << args << ": " << r.err;
    EXPECT_TRUE(has(r.err, "--allow-plugin-dirs")) << r.err;
    EXPECT_FALSE(fs::exists(marker)) << args;
  }
  EXPECT_FALSE(fs::exists(dir_ / "run"));
  EXPECT_FALSE(fs::exists(dir_ / "r.html"));
  // validate never loads them, consent or not.
  const Result v = run("validate " + e.string(), env);
  EXPECT_EQ(v.code, 0) << v.err;
  EXPECT_FALSE(fs::exists(marker));
  // With consent the library is loaded (its constructor ran): the marker can appear.
  const Result ok = run("crossval --allow-plugin-dirs " + e.string(), env);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(marker));
}

// --- 5. overrides are checked like the file ----------------------------------------------

TEST_F(Cli, OverridesAreCheckedLikeTheFileBeforeAnythingIsWritten) {
  const fs::path exp = write("tiny.yaml", kTiny), out = dir_ / "run";
  for (const std::string& set :
       {std::string("--set ga.elitism=100"), std::string("--set ga.elitism=40"),
        std::string("--set ga.population=32 --set ga.elitism=32"),
        std::string("--set ga.tournament=1000"), std::string("--set tests.food_distance_min=500"),
        std::string("--set tests.food_angle_min_deg=120")}) {
    const Result r = run("evolve " + exp.string() + " --out " + out.string() + " " + set);
    EXPECT_EQ(r.code, 2) << set;
    EXPECT_EQ(lines(r.err), 1) << set << ": " << r.err;
    EXPECT_EQ(r.err.rfind("animat: --set: ", 0), 0u) << set << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << set;
  }
  // Of two keys, the override that breaks a valid file is named, the other located in it.
  const fs::path four = write("four.yaml", replaced(kTiny, "elitism: 1,", "elitism: 4,"));
  const Result pair =
      run("evolve " + four.string() + " --out " + out.string() + " --set ga.population=4");
  EXPECT_TRUE(has(pair.err,
                  "animat: --set: ga.population: ga.elitism (4) must be smaller than "
                  "ga.population (4)"))
      << pair.err;
  const Result file = run("evolve " + four.string() + " --out " + out.string() +
                          " --set ga.elitism=2 --set ga.population=2");
  EXPECT_TRUE(has(file.err, "--set: ga.elitism: ")) << file.err;
  const fs::path bad = write("bad.yaml", replaced(kTiny, "elitism: 1,", "elitism: 6,"));
  const Result located = run("evolve " + bad.string() + " --out " + out.string());
  EXPECT_TRUE(has(located.err, bad.string() + ":7:") && has(located.err, ": ga.elitism: "))
      << located.err;
  EXPECT_FALSE(fs::exists(out));
  const Result replay =
      run("replay " + kEmbryo + " --set ga.elitism=100 --html " + (dir_ / "r.html").string());
  EXPECT_EQ(replay.code, 2);
  EXPECT_TRUE(has(replay.err, "--set: ga.elitism")) << replay.err;
  EXPECT_FALSE(fs::exists(dir_ / "r.html"));
}

// --- 6. every run of a job array can be resumed and replayed -----------------------------

TEST_F(Cli, ARunIndexWithASeedAboveTwoBillionResumesAndReplays) {
  const fs::path exp = write("tiny.yaml", kTiny), base = dir_ / "array";
  ASSERT_EQ(run("evolve " + exp.string() + " --run-index 8 --out " + base.string()).code, 0);
  const fs::path run_dir = base / "run_008";
  std::smatch m;
  const std::string yaml = slurp(run_dir / "experiment.yaml");
  ASSERT_TRUE(std::regex_search(yaml, m, std::regex("\nseed: ([0-9]+)")));
  EXPECT_GT(std::stoll(m[1]), 2000000000LL);
  EXPECT_EQ(run("validate " + (run_dir / "experiment.yaml").string()).code, 0);
  const Result r = run("evolve --resume " + run_dir.string());
  EXPECT_EQ(r.code, 0) << r.err;
  const Result replay = run("replay " + (run_dir / "champion.yaml").string() + " --html " +
                            (dir_ / "r.html").string());
  EXPECT_EQ(replay.code, 0) << replay.err;
  EXPECT_TRUE(has(replay.out, ": identical)")) << replay.out;
}

// --- 7. no exception leaves main ---------------------------------------------------------

TEST_F(Cli, SymbolicLinkLoopsInAPluginFolderAreReportedNotThrown) {
  const fs::path plugins = dir_ / "plugins";
  fs::create_directories(plugins);
  fs::create_symlink("loop.so", plugins / "loop.so");
  fs::create_symlink("dir_loop", plugins / "dir_loop");
  const std::string env =
      "ANIMAT_PLUGIN_PATH=" + plugins.string() + ":" + (plugins / "dir_loop").string();
  const Result p = run("plugins", env);
  EXPECT_EQ(p.code, 0) << p.err;
  EXPECT_TRUE(has(p.err, "loop.so: cannot follow")) << p.err;
  const Result v =
      run("validate " + std::string(ANIMAT_SOURCE_DIR) + "/experiments/quick.yaml", env);
  EXPECT_EQ(v.code, 0) << v.err;
}

TEST_F(Cli, ARunWithRelativePluginDirsResumesFromAnywhere) {
  const fs::path examples = fs::path(ANIMAT_BINARY).parent_path() / "plugin_examples";
  fs::create_directories(dir_ / "exp" / "mine");
  fs::copy_file(examples / "example_task.so", dir_ / "exp" / "mine" / "example_task.so");
  const fs::path exp = write("exp/e.yaml", kTiny + "task: distance\nplugin_dirs: [mine]\n");
  const fs::path run_dir = dir_ / "elsewhere" / "run";
  ASSERT_EQ(run("evolve --allow-plugin-dirs " + exp.string() + " --generations 1 --out " +
                run_dir.string())
                .code,
            0);
  const Result refused = run("evolve --resume " + run_dir.string() + " --generations 2");
  EXPECT_EQ(refused.code, 2);
  EXPECT_TRUE(has(refused.err, "experiment.yaml:")) << refused.err;
  EXPECT_TRUE(has(refused.err, "--allow-plugin-dirs")) << refused.err;
  const Result r =
      run("evolve --resume " + run_dir.string() + " --generations 2 --allow-plugin-dirs");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "reached ga.max_generations = 2")) << r.out;
}

// --- 8. special files are written to, never replaced -------------------------------------

TEST_F(Cli, OutputsToAFifoOrThroughLinksKeepTheFilesThemselves) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  std::string got;
  std::thread reader([&] {
    const int fd = ::open(fifo.c_str(), O_RDONLY);
    char buf[4096];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) got.append(buf, n);
    ::close(fd);
  });
  const Result r = run("genome --random --seed 3 -o " + fifo.string());
  // Should the command have failed before opening the FIFO, the reader is let go.
  if (const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK); w >= 0) ::close(w);
  reader.join();
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_EQ(got, run("genome --random --seed 3").out);

  // A link to a regular file: the file is replaced, the link stays.
  const fs::path real = write("real.yaml", "old\n"), link = dir_ / "link.yaml";
  fs::create_symlink(real, link);
  ASSERT_EQ(run("genome --random --seed 3 -o " + link.string()).code, 0);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(slurp(real), got);

  // A link to /proc/self/fd/1 while stdout is a pipe: the SVG goes down the pipe.
  write("run/generations.csv",
        "generation,best_fitness,mean_fitness,median_fitness\n0,1,0.5,0.4\n");
  const fs::path out = dir_ / "stdout.svg";
  fs::create_symlink("/proc/self/fd/1", out);
  const std::string cmd = std::string(ANIMAT_BINARY) + " plot " + (dir_ / "run").string() +
                          " --svg " + out.string() + " | cat";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string svg;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) svg.append(buf, n);
  EXPECT_EQ(::pclose(pipe), 0);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg.substr(0, 100);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(out)));
}

// --- 9. genome files: a size cap, no duplicate keys --------------------------------------

TEST_F(Cli, GenomeFilesAreCappedAndRefuseDuplicateKeys) {
  std::string big = "format: animat-genome\nversion: 1\nelements:\n";
  while (big.size() < (2 << 20)) big += "  - {type: P, sign: +1, coords: [1, 2]}\n";
  const fs::path huge = write("huge.yaml", big);
  const auto begin = std::chrono::steady_clock::now();
  const Result r = run("genome " + huge.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(has(r.err, huge.string() + ":1:1: file: ")) << r.err;
  EXPECT_TRUE(has(r.err, "is more than the limit of 1048576")) << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - begin, std::chrono::seconds(20));
  const std::string head = "format: animat-genome\nversion: 1\n";
  for (const auto& [text, where] : std::vector<std::pair<std::string, std::string>>{
           {head + "elements:\n  - {type: P, type: T, sign: +1, coords: [1, 2]}\n",
            ":4:15: elements[0].type: duplicate key"},
           {head + "elements: []\nelements: []\n", ":4:1: elements: duplicate key"},
           {head + "origin: {seed: \"1\", seed: \"2\"}\nelements: []\n",
            ":3:21: origin.seed: duplicate key"}}) {
    const fs::path g = write("dup.yaml", text);
    const Result d = run("genome " + g.string());
    EXPECT_EQ(d.code, 2) << text;
    EXPECT_EQ(lines(d.err), 1) << d.err;
    EXPECT_TRUE(has(d.err, g.string() + where)) << d.err;
  }
}

// --- 10. the rest --------------------------------------------------------------------------

TEST_F(Cli, ABadEvaluationSeedIsLocated) {
  const std::string text =
      replaced(slurp(kEmbryo), "elements:", "origin:\n  evaluation_seed: \"abc\"\nelements:");
  const fs::path g = write("g.yaml", text);
  const Result r = run("replay " + g.string() + " --html " + (dir_ / "r.html").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(
      std::regex_search(r.err, std::regex("g\\.yaml:[0-9]+:20: origin\\.evaluation_seed: ")))
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "r.html"));
}

TEST_F(Cli, ResumeRemovesOnlyItsOwnStaleTemporaryFiles) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
  ASSERT_EQ(run("evolve " + exp.string() + " --out " + run_dir.string()).code, 0);
  // The temporary files a killed process left carry the suffix its marker records.
  const std::string marker = slurp(run_dir / ".animat-run");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(marker, m, std::regex("temporary: ([A-Za-z0-9]{6})"))) << marker;
  const std::string suffix = m[1];
  const std::string stale[] = {".checkpoint_000004.yaml.tmp." + suffix,
                               ".generations.csv.tmp." + suffix};
  for (const std::string& f : stale) write("run/" + f, "partial");
  // Look-alikes of temporary files the run never made stay.
  const char* others[] = {
      ".notes.txt.tmp."
      "Ab12Cd",
      "champion.yaml.tmp", ".champion.yaml.tmp.x", ".champion.yaml.tmp.backup",
      ".generations.csv.tmp.zz99ZZ"};
  for (const char* other : others) write(std::string("run/") + other, "not ours");
  write(".generations.csv.tmp." + suffix, "outside the run");
  const Result r = run("evolve --resume " + run_dir.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "removed 2 temporary files")) << r.err;
  for (const std::string& f : stale) EXPECT_FALSE(fs::exists(run_dir / f)) << f;
  for (const char* other : others) EXPECT_TRUE(fs::exists(run_dir / other)) << other;
  EXPECT_TRUE(fs::exists(dir_ / (".generations.csv.tmp." + suffix)));
  // --force too removes only what the run made.
  ASSERT_EQ(run("evolve " + exp.string() + " --out " + run_dir.string() + " --force").code, 0);
  for (const char* other : others) EXPECT_TRUE(fs::exists(run_dir / other)) << other;
}

TEST_F(Cli, AnEditedCheckpointIsSkippedForThePreviousOne) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
  ASSERT_EQ(run("evolve " + exp.string() + " --out " + run_dir.string()).code, 0);
  const std::string csv = slurp(run_dir / "generations.csv");
  const std::string champion = slurp(run_dir / "champion.yaml");
  const fs::path last = run_dir / "checkpoint_000003.yaml";
  write("run/checkpoint_000003.yaml",
        replaced(slurp(last), "\ngeneration: 3\n", "\ngeneration: -1\n"));
  const Result r = run("evolve --resume " + run_dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "skipped " + last.string())) << r.err;
  EXPECT_TRUE(has(r.err, "checksum")) << r.err;
  EXPECT_EQ(untimed(slurp(run_dir / "generations.csv")), untimed(csv));
  EXPECT_EQ(unsessioned(slurp(run_dir / "champion.yaml")), unsessioned(champion));
}

TEST_F(Cli, TitlesWithInvalidUtf8GiveValidSvgAndHtml) {
  write("run/generations.csv",
        "generation,best_fitness,mean_fitness,median_fitness\n0,1,0.5,0.4\n");
  const fs::path svg = dir_ / "f.svg";
  const Result r = run("plot " + (dir_ / "run").string() + " --svg " + svg.string() +
                       " --title \"$(printf 'caf\\351 \\377')\"");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = slurp(svg);
  EXPECT_TRUE(has(text, "caf\xEF\xBF\xBD \xEF\xBF\xBD")) << text.substr(0, 400);
  EXPECT_FALSE(has(text, "\xE9")) << text.substr(0, 400);
  // A genome file whose name is not UTF-8 becomes the replay's title.
  const fs::path g = dir_ / "g\xE9.yaml";
  fs::copy_file(kEmbryo, g);
  const fs::path html = dir_ / "r.html";
  ASSERT_EQ(run("replay '" + g.string() + "' --html " + html.string()).code, 0);
  const std::string page = slurp(html);
  EXPECT_TRUE(has(page, "g\xEF\xBF\xBD.yaml under")) << page.size();
  EXPECT_FALSE(has(page, "g\xE9.yaml"));
}

TEST_F(Cli, AnalyzeRefusesNonFiniteNumbers) {
  for (const char* bad : {"--distance nan", "--distance inf", "--angle nan"}) {
    const Result r = run("analyze " + kEmbryo + " " + bad + " --out " + (dir_ / "a").string());
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "a")) << bad;
  }
}

TEST_F(Cli, AChampionOfAGenerationsRunReplaysUnderItsOriginalExperiment) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
  ASSERT_EQ(run("evolve " + exp.string() + " --generations 2 --out " + run_dir.string()).code, 0);
  const Result r = run("replay " + (run_dir / "champion.yaml").string() + " --experiment " +
                       exp.string() + " --html " + (dir_ / "r.html").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(has(r.err, "another experiment")) << r.err;
  EXPECT_TRUE(has(r.out, ": identical)")) << r.out;
}

}  // namespace

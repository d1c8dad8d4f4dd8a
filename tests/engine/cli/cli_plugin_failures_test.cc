// Every documented failure value of every plugin callback (plugins/animat_plugin.h), through the
// real build/animat binary: the test plugin failing_parts returns the one that ANIMAT_TEST_FAIL
// names. A failing callback ends the command with one line naming the plugin and exit code 2,
// nothing written; a file whose registration fails or throws, or that is not a regular file, is
// skipped with its reason and every command runs on. Never a crash, an abort or a hang.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <string>
#include <vector>

#include "tests/engine/cli/cli_fixture.h"

namespace {

using namespace animat_test;

class CliPluginFailures : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    fs::create_directories(work());
  }
  // Where the commands run, apart from the fixture's own out and err files.
  fs::path work() const { return dir_ / "w"; }
};

const std::string kFailing = "ANIMAT_PLUGIN_PATH=" ANIMAT_FAILING_PLUGIN_DIR;
const std::string kQuick = ANIMAT_SOURCE_DIR "/experiments/quick.yaml";

// A 14-cell body of the given parts, one generation of six in well under a second.
std::string experiment(const std::string& backend, const std::string& controller,
                       const std::string& task) {
  return "format: animat-experiment\nversion: 1\nname: failing\nbackend: " + backend +
         "\ntask: " + task + "\nscene: {start: body, controller: " + controller +
         "}\n"
         "development: {steps: 200}\n"
         "tests: {locomotion_steps: 200, settle_steps: 20, food_steps: 200}\n"
         "fitness: {t_max: 200}\n"
         "ga: {population: 6, elitism: 1, tournament: 2, max_generations: 1}\n" +
         (backend == "native" ? "" : "crossval: {backends: [" + backend + ", native]}\n");
}

struct Failure {
  std::string callback;  // ANIMAT_TEST_FAIL
  std::string backend, controller, task;
  std::string says;  // in the one line
};

// The backend's failures under the chemotaxis task (its food tests are lanes of a world of
// their own); the controller's too (its clone is the snapshot at the end of test 1).
const std::vector<Failure> kFailures = {
    {"backend.create", "failing", "waveform", "chemotaxis",
     "create failing on purpose (plugin backend 'failing': could not create a world)"},
    {"backend.configure", "failing", "waveform", "chemotaxis",
     "configure failing on purpose (plugin backend 'failing': could not be configured)"},
    {"backend.step", "failing", "waveform", "chemotaxis",
     "step failing on purpose (plugin backend 'failing': could not step)"},
    {"controller.create", "native", "failing", "chemotaxis",
     "create failing on purpose (plugin controller 'failing': could not create one)"},
    {"controller.configure", "native", "failing", "chemotaxis",
     "configure failing on purpose (plugin controller 'failing': could not be configured)"},
    {"controller.clone", "native", "failing", "chemotaxis",
     "controller 'failing': could not clone a controller"},
    {"controller.step", "native", "failing", "chemotaxis", "controller 'failing': could not step"},
    {"task.fitness", "native", "waveform", "failing",
     "fitness failing on purpose (plugin task 'failing': could not compute a fitness)"},
    {"task.configure", "native", "waveform", "failing",
     "configure failing on purpose (plugin task 'failing': could not be configured)"},
};

// What the failures below are measured against: each part of the test plugin works.
TEST_F(CliPluginFailures, TheTestPluginRunsWhenNothingFails) {
  int k = 0;
  for (const Failure& f : {kFailures[0], kFailures[3], kFailures[7]}) {
    const fs::path e = write("w/e.yaml", experiment(f.backend, f.controller, f.task));
    const fs::path out = work() / ("run" + std::to_string(k++));
    const Result r =
        run("evolve " + e.string() + " --out " + out.string(), kFailing + " timeout 120");
    EXPECT_EQ(r.code, 0) << f.backend << " " << f.controller << " " << f.task << ": " << r.err;
    EXPECT_TRUE(fs::exists(out / "champion.yaml")) << f.callback;
  }
}

TEST_F(CliPluginFailures, EachFailureValueEndsEvolveWithOneLineAndExitCode2) {
  for (const Failure& f : kFailures) {
    const fs::path e = write("w/e.yaml", experiment(f.backend, f.controller, f.task));
    const auto before = tree(work());
    for (const std::string threads : {"1", "2"}) {
      const Result r = run(
          "evolve " + e.string() + " --threads " + threads + " --out " + (work() / "run").string(),
          kFailing + " ANIMAT_TEST_FAIL=" + f.callback + " timeout 120");
      EXPECT_EQ(r.code, 2) << f.callback << ": " << r.err;
      EXPECT_EQ(lines(r.err), 1) << f.callback << ": " << r.err;
      EXPECT_EQ(r.err.rfind("animat: ", 0), 0u) << f.callback << ": " << r.err;
      EXPECT_TRUE(has(r.err, f.says)) << f.callback << ": " << r.err;
      EXPECT_EQ(tree(work()), before) << f.callback;
    }
  }
}

// The cross-validation of random genomes evaluates them in parallel too.
TEST_F(CliPluginFailures, AFailingBackendEndsCrossvalWithOneLineAndExitCode2) {
  const fs::path e = write("w/e.yaml", experiment("failing", "grn", "chemotaxis"));
  const auto before = tree(work());
  for (const std::string callback : {"backend.configure", "backend.create", "backend.step"}) {
    const Result r = run("crossval " + e.string() + " --genomes 2",
                         kFailing + " ANIMAT_TEST_FAIL=" + callback + " timeout 120");
    EXPECT_EQ(r.code, 2) << callback << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << callback << ": " << r.err;
    EXPECT_TRUE(has(r.err, "backend 'failing'")) << callback << ": " << r.err;
    EXPECT_EQ(tree(work()), before);
  }
}

TEST_F(CliPluginFailures, AFailedRegistrationSkipsTheFile) {
  const std::string env = kFailing + " ANIMAT_TEST_FAIL=register timeout 60";
  const Result p = run("plugins", env);
  EXPECT_EQ(p.code, 0) << p.err;
  EXPECT_TRUE(has(p.err, "skipped " ANIMAT_FAILING_PLUGIN_DIR
                         "/failing_parts.so: registration failed (returned 1)"))
      << p.err;
  EXPECT_FALSE(has(p.out, "failing")) << p.out;
  EXPECT_EQ(run("validate " + kQuick, env).code, 0);
  // An experiment naming its parts is refused as naming unknown ones.
  const fs::path e = write("w/e.yaml", experiment("failing", "waveform", "chemotaxis"));
  const auto before = tree(work());
  const Result r = run("evolve " + e.string() + " --out " + (work() / "run").string(), env);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_TRUE(has(r.err, "unknown backend 'failing'")) << r.err;
  EXPECT_EQ(tree(work()), before);
}

TEST_F(CliPluginFailures, ARegistrationThatThrowsSkipsTheFile) {
  const std::string env = "ANIMAT_PLUGIN_PATH=" ANIMAT_THROWING_PLUGIN_DIR " timeout 120";
  const Result p = run("plugins", env);
  EXPECT_EQ(p.code, 0) << p.err;
  // Through plugin_export.h's entry point: a failed registration; a bare entry point: caught.
  EXPECT_TRUE(has(p.err, "throwing_entry.so: registration failed (returned -1)")) << p.err;
  EXPECT_TRUE(
      has(p.err, "throwing_raw_entry.so: registration threw: raw entry throwing on purpose"))
      << p.err;
  EXPECT_TRUE(has(p.out, "native")) << p.out;
  EXPECT_EQ(run("validate " + kQuick, env).code, 0);
  const fs::path e = write("w/e.yaml", experiment("native", "waveform", "chemotaxis"));
  const Result r = run("evolve " + e.string() + " --out " + (work() / "run").string(), env);
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(CliPluginFailures, OnlyRegularFilesOfAPluginFolderAreOpened) {
  const fs::path plugins = work() / "plugins";
  fs::create_directories(plugins);
  ASSERT_EQ(::mkfifo((plugins / "a.so").c_str(), 0644), 0);
  fs::create_symlink("/dev/null", plugins / "null.so");
  fs::create_directories(plugins / "folder.so");
  const auto before = tree(work());
  // dlopen of a FIFO would wait for a writer: the timeout ends a hang with 124.
  const std::string env = "ANIMAT_PLUGIN_PATH=" + plugins.string() + " timeout 60";
  const Result p = run("plugins", env);
  EXPECT_EQ(p.code, 0) << p.err;
  EXPECT_TRUE(
      has(p.err, "skipped " + (plugins / "a.so").string() + ": not a regular file (a FIFO)"))
      << p.err;
  EXPECT_TRUE(has(p.err, "null.so: not a regular file (a character device)")) << p.err;
  EXPECT_FALSE(has(p.err, "folder.so")) << p.err;
  EXPECT_TRUE(has(p.out, "native")) << p.out;
  const Result v = run("validate " + kQuick, env);
  EXPECT_EQ(v.code, 0) << v.err;
  const fs::path e = write("w/e.yaml", experiment("native", "waveform", "chemotaxis"));
  const Result r = run("evolve " + e.string() + " --out " + (work() / "run").string(), env);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(plugins / "a.so")));
  fs::remove_all(work() / "run");
  fs::remove(e);
  EXPECT_EQ(tree(work()), before);
}

// The host copies what a plugin registers: a descriptor, strings and table on the stack of the
// registration function, scrubbed after it, still give the plugin's name, keys and results.
TEST_F(CliPluginFailures, ADescriptorOnTheRegistrationStackIsCopied) {
  const std::string env = "ANIMAT_PLUGIN_PATH=" ANIMAT_STACK_PLUGIN_DIR;
  const Result p = run("plugins", env);
  EXPECT_EQ(p.code, 0) << p.err;
  EXPECT_TRUE(has(p.out, "stacked")) << p.out;
  EXPECT_TRUE(has(p.out, "test 1's displacement, registered from the stack")) << p.out;
  EXPECT_TRUE(has(p.out, "fitness.t_max")) << p.out;
  const fs::path e = write("w/e.yaml", experiment("native", "waveform", "stacked"));
  const Result r = run("evolve " + e.string() + " --out " + (work() / "run").string(), env);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(slurp(work() / "run" / "champion.yaml"), "fitness: ")) << r.err;
}

}  // namespace

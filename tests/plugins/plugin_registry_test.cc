// Plugin loading: the first-party plugins, the example built against the header alone, and
// each kind of bad plugin reported for its file and skipped.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/input_error.h"
#include "engine/evaluation/evaluator.h"
#include "genome/genome_file.h"
#include "plugins/first_party.h"
#include "plugins/plugin_registry.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

bool mentions(const std::vector<std::string>& problems, const std::string& file,
              const std::string& why) {
  for (const std::string& p : problems)
    if (p.find(file) != std::string::npos && p.find(why) != std::string::npos) return true;
  return false;
}

TEST(PluginRegistry, HoldsTheFirstPartyPartsBuiltIn) {
  PluginRegistry r;
  EXPECT_TRUE(r.problems().empty());
  for (const auto& [kind, name] : std::vector<std::pair<animat_plugin_kind, std::string>>{
           {ANIMAT_PLUGIN_BACKEND, "native"},
           {ANIMAT_PLUGIN_BACKEND, "box2d"},
           {ANIMAT_PLUGIN_CONTROLLER, "grn"},
           {ANIMAT_PLUGIN_CONTROLLER, "waveform"},
           {ANIMAT_PLUGIN_TASK, "chemotaxis"},
           {ANIMAT_PLUGIN_TASK, "locomotion"}}) {
    const PluginInfo* p = r.find(kind, name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_NE(p->built_in, nullptr) << name;
    EXPECT_TRUE(p->file.empty()) << name;
  }
  EXPECT_THROW(r.require(ANIMAT_PLUGIN_TASK, "nosuchtask"), InputError);
}

TEST(PluginRegistry, ExamplePluginBuiltAgainstTheHeaderAloneLoadsAndRuns) {
  PluginRegistry r;
  r.load({ANIMAT_BINARY_DIR "/plugin_examples"});
  const PluginInfo* p = r.find(ANIMAT_PLUGIN_TASK, "distance");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->file.filename(), "example_task.so");
  Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/quick.yaml");
  e.task = "distance";
  const Genome g =
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed2.yaml");
  const Evaluation ev = evaluate(g, e, r, 1);
  ASSERT_TRUE(ev.viable) << ev.reason;
  EXPECT_EQ(ev.fitness, ev.displacement);  // the example's fitness: displacement in u
  EXPECT_EQ(ev.food_steps[0], 0);          // and no food tests
}

TEST(PluginRegistry, BadPluginsAreReportedPerFileAndSkipped) {
  const fs::path dir =
      fs::temp_directory_path() / ("animat_bad_plugins_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "garbage.so") << "this is not a shared object";
  PluginRegistry r;
  r.load({ANIMAT_BAD_PLUGIN_DIR, dir});
  const auto& problems = r.problems();
  EXPECT_TRUE(mentions(problems, "bad_abi.so", "built for plugin ABI 6; this program takes ABI 5"));
  EXPECT_TRUE(mentions(problems, "abi4_controller.so", "rebuild it against ABI 5"));
  EXPECT_TRUE(mentions(problems, "no_entry.so", "no animat_plugin_register entry point"));
  EXPECT_TRUE(mentions(problems, "duplicate_native.so", "backend 'native' is already provided"));
  EXPECT_TRUE(mentions(problems, "garbage.so", "not loadable"));
  EXPECT_TRUE(mentions(problems, "holey_backend.so", "'holey': callback release is NULL"));
  EXPECT_TRUE(mentions(problems, "holey_task.so", "'holey': callback configure is NULL"));
  EXPECT_TRUE(mentions(problems, "odd_task.so", "'odd': food_tests 99 is not between 0 and 4"));
  EXPECT_TRUE(mentions(problems, "spaced_name.so", "a plugin name with spaces or control"));
  EXPECT_EQ(problems.size(), 9u);
  EXPECT_EQ(r.find(ANIMAT_PLUGIN_BACKEND, "holey"), nullptr);
  EXPECT_EQ(r.find(ANIMAT_PLUGIN_TASK, "holey"), nullptr);
  EXPECT_EQ(r.find(ANIMAT_PLUGIN_TASK, "future"), nullptr);
  ASSERT_NE(r.find(ANIMAT_PLUGIN_BACKEND, "native"), nullptr);
  EXPECT_NE(r.find(ANIMAT_PLUGIN_BACKEND, "native")->built_in, nullptr);
  fs::remove_all(dir);
}

// A plugin that reads a key its config_keys do not declare fails the run, naming the key.
TEST(PluginRegistry, APluginReadingAKeyItDoesNotDeclareIsStopped) {
  PluginRegistry r;
  r.load({ANIMAT_FAILING_PLUGIN_DIR});
  Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/quick.yaml");
  e.backend = "failing";
  EXPECT_NO_THROW(r.parts(e)->backend());
  setenv("ANIMAT_TEST_FAIL", "undeclared", 1);
  try {
    r.parts(e);
    ADD_FAILURE() << "not stopped";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what())
                  .find("backend 'failing': reads the key 'physics.spring_k', "
                        "which its config_keys do not declare"),
              std::string::npos)
        << err.what();
  }
  unsetenv("ANIMAT_TEST_FAIL");
}

}  // namespace
}  // namespace animat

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

TEST(PluginRegistry, LoadsTheFirstPartyPlugins) {
  PluginRegistry r;
  r.load({ANIMAT_BINARY_DIR});
  EXPECT_TRUE(r.problems().empty()) << r.problems()[0];
  for (const auto& [kind, name] : std::vector<std::pair<animat_plugin_kind, std::string>>{
           {ANIMAT_PLUGIN_BACKEND, "native"},
           {ANIMAT_PLUGIN_BACKEND, "box2d"},
           {ANIMAT_PLUGIN_CONTROLLER, "grn"},
           {ANIMAT_PLUGIN_CONTROLLER, "waveform"},
           {ANIMAT_PLUGIN_TASK, "chemotaxis"},
           {ANIMAT_PLUGIN_TASK, "locomotion"}})
    EXPECT_NE(r.find(kind, name), nullptr) << name;
  EXPECT_THROW(r.require(ANIMAT_PLUGIN_TASK, "nosuchtask"), InputError);
}

// The same evaluation through the loaded plugins and through the in-process parts.
TEST(PluginRegistry, PluginsEvaluateExactlyAsTheBuiltInParts) {
  PluginRegistry r;
  r.load({ANIMAT_BINARY_DIR});
  Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/quick.yaml");
  const Genome g =
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed2.yaml");
  for (const char* backend : {"native", "box2d"}) {
    e.backend = backend;
    const Evaluation a = evaluate(g, e, r, 7);
    const Evaluation b = evaluate(g, e, first_party_components(), 7);
    EXPECT_TRUE(a.viable) << a.reason;
    EXPECT_EQ(a.fitness, b.fitness) << backend;
    EXPECT_EQ(a.remaining, b.remaining) << backend;
  }
}

TEST(PluginRegistry, ExamplePluginBuiltAgainstTheHeaderAloneLoadsAndRuns) {
  PluginRegistry r;
  r.load({ANIMAT_BINARY_DIR, ANIMAT_BINARY_DIR "/plugin_examples"});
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
  r.load({ANIMAT_BINARY_DIR, ANIMAT_BAD_PLUGIN_DIR, dir});
  const auto& problems = r.problems();
  EXPECT_TRUE(mentions(problems, "bad_abi.so", "ABI version 5, this program takes 1 to 4"));
  EXPECT_TRUE(mentions(problems, "no_entry.so", "no animat_plugin_register entry point"));
  EXPECT_TRUE(mentions(problems, "duplicate_native.so", "backend 'native' is already provided"));
  EXPECT_TRUE(mentions(problems, "garbage.so", "not loadable"));
  EXPECT_TRUE(mentions(problems, "holey_backend.so", "'holey': callback destroy is NULL"));
  EXPECT_TRUE(mentions(problems, "holey_task.so", "'holey': callback release is NULL"));
  EXPECT_TRUE(mentions(problems, "odd_task.so", "'odd': food_tests 99 is not between 0 and 4"));
  EXPECT_TRUE(mentions(problems, "spaced_name.so", "a plugin name with spaces or control"));
  EXPECT_EQ(problems.size(), 8u);
  EXPECT_EQ(r.find(ANIMAT_PLUGIN_BACKEND, "holey"), nullptr);
  EXPECT_EQ(r.find(ANIMAT_PLUGIN_TASK, "holey"), nullptr);
  EXPECT_EQ(r.find(ANIMAT_PLUGIN_TASK, "future"), nullptr);
  ASSERT_NE(r.find(ANIMAT_PLUGIN_BACKEND, "native"), nullptr);
  EXPECT_EQ(r.find(ANIMAT_PLUGIN_BACKEND, "native")->file.filename(), "animat_backend_native.so");
  fs::remove_all(dir);
}

// A plugin built for ABI 1 loads, and the callbacks ABI 2 added read as absent: the batch
// outputs fall back to one call per cell, the silent-input hint is dropped.
TEST(PluginRegistry, Abi1PluginLoadsWithoutTheAbi2Callbacks) {
  PluginRegistry r;
  r.load({ANIMAT_BINARY_DIR, ANIMAT_BAD_PLUGIN_DIR});
  ASSERT_NE(r.find(ANIMAT_PLUGIN_CONTROLLER, "abi1"), nullptr);
  const Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/quick.yaml");
  const auto c = r.controller("abi1", e, Genome{});
  c->set_num_cells(3);
  c->set_silent_inputs(0b10111u);
  for (int k = 0; k < kNumOutputs; ++k) {
    std::vector<double> out(3, -1.0);
    c->outputs(static_cast<OutputRole>(k), out);
    EXPECT_EQ(out, std::vector<double>(3, 0.25 * k));
  }
}

}  // namespace
}  // namespace animat

// The plugin boundary changes nothing: every experiment of experiments/ gives the same results,
// to the bit, with its parts exported through the C ABI (tests/plugins/abi_first_party.cc, a
// real plugin library) as with the parts built in.
#include <gtest/gtest.h>

#include <filesystem>

#include "base/rng.h"
#include "engine/evaluation/evaluator.h"
#include "genome/genome_file.h"
#include "genome/genome_random.h"
#include "plugins/first_party.h"
#include "plugins/plugin_registry.h"
#include "tests/engine/evaluation/expect_evaluation.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

// The same outcome, and simulated for as many steps.
void expect_identical(const Evaluation& a, const Evaluation& b, const std::string& what) {
  test::expect_same(a, b, what);
  EXPECT_EQ(a.simulated_steps, b.simulated_steps) << what;
}

void expect_identical(const StateView& a, const StateView& b, const std::string& what) {
  ASSERT_EQ(a.num_cells(), b.num_cells()) << what;
  EXPECT_TRUE((a.x == b.x).all() && (a.y == b.y).all() && (a.vx == b.vx).all() &&
              (a.vy == b.vy).all())
      << what;
}

// The experiment with each part replaced by its export through the ABI.
Experiment through_abi(Experiment e, const std::string& backend) {
  e.backend = backend;
  e.scene.controller += "_abi";
  if (e.task == "chemotaxis") e.task = "chemotaxis_abi";
  return e;
}

TEST(FirstPartyIdentity, EveryExperimentRunsTheSameThroughTheAbiAndInProcess) {
  PluginRegistry plugins;
  plugins.load({ANIMAT_ABI_PLUGIN_DIR});
  ASSERT_TRUE(plugins.problems().empty()) << plugins.problems()[0];
  const Components& in_process = first_party_components();
  int files = 0, viable = 0;
  for (const auto& entry : fs::directory_iterator(ANIMAT_SOURCE_DIR "/experiments")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    Experiment e = read_experiment_file(entry.path());
    // Shorter tests, the same keys otherwise: every part runs, in every phase.
    e.model.tests.locomotion_steps = std::min(e.model.tests.locomotion_steps, 800);
    e.model.tests.food_steps = std::min(e.model.tests.food_steps, 400);
    e.model.tests.heading_window = std::min(e.model.tests.heading_window, 50);
    std::vector<std::pair<std::string, std::string>> pairs;  // (built in, through the ABI)
    for (const std::string& backend : e.crossval.backends) {
      pairs.emplace_back(backend, backend + "_abi");
      if (backend == "native") pairs.emplace_back(backend, "native_abi_single");
    }
    for (const auto& [backend, abi] : pairs) {
      e.backend = backend;
      const Experiment x = through_abi(e, abi);
      const std::string what = entry.path().filename().string() + " on " + abi;
      if (e.scene.controller != "grn" || !e.scene.genome.empty()) {
        BodySimulation a = start_scene(x, abi, plugins), b = start_scene(e, backend, in_process);
        for (int t = 0; t < 300; ++t) {
          a.step();
          b.step();
        }
        expect_identical(a.state(), b.state(), what);
      }
      if (e.scene.controller != "grn") continue;
      // The experiment's genome if it names one, two evolved ones, and random genomes.
      std::vector<Genome> genomes;
      if (!e.scene.genome.empty()) genomes.push_back(read_genome_file(e.resolve(e.scene.genome)));
      for (const char* name : {"embryo_1015.yaml", "spinner_seed8.yaml"})
        genomes.push_back(
            read_genome_file(fs::path(ANIMAT_SOURCE_DIR "/experiments/genomes") / name));
      Rng rng(17);
      for (int k = 0; k < 3; ++k) genomes.push_back(random_genome(e.ga.random_genome, rng));
      for (std::size_t k = 0; k < genomes.size(); ++k) {
        const Evaluation a = evaluate(genomes[k], x, plugins, 100 + k);
        expect_identical(a, evaluate(genomes[k], e, in_process, 100 + k),
                         what + ", genome " + std::to_string(k));
        viable += a.viable;
      }
    }
  }
  EXPECT_GE(files, 6);
  EXPECT_GE(viable, 2);  // the comparison covered the food tests too
}

}  // namespace
}  // namespace animat

// Each first-party part reads the keys it declares and no other: with every other key of the
// schema set away from its value, the part does the same to the bit.
#include <gtest/gtest.h>

#include <variant>

#include "engine/evaluation/experiment_scene.h"
#include "genome/genome_file.h"
#include "plugins/first_party.h"
#include "plugins/plugin_config.h"

namespace animat {
namespace {

// The experiment with every key the part does not declare moved: numbers scaled and shifted,
// whole numbers and enumerations to the next value, booleans flipped, lists of numbers changed.
Experiment moved_undeclared(const Experiment& e, const FirstPartyPart& part) {
  Experiment out = e;
  ConfigSchema schema = experiment_schema(out);
  for (const ConfigField& f : schema.fields()) {
    bool declared = false;
    for (const char* const* k = part.keys; *k; ++k) declared = declared || key_matches(*k, f.path);
    if (declared) continue;
    if (auto* d = std::get_if<double*>(&f.target)) **d = **d * 1.5 + 0.25;
    if (auto* i = std::get_if<int*>(&f.target)) **i += 1;
    if (auto* b = std::get_if<bool*>(&f.target)) **b = !**b;
    if (auto* en = std::get_if<EnumBinding>(&f.target))
      en->set((en->get() + 1) % static_cast<int>(en->names.size()));
    if (auto* v = std::get_if<std::vector<double>*>(&f.target))
      for (double& x : **v) x = x * 1.5 + 0.25;
    if (auto* s = std::get_if<std::span<double>>(&f.target))
      for (double& x : *s) x = x * 1.5 + 0.25;
  }
  return out;
}

void expect_same_state(const StateView& a, const StateView& b, const std::string& what) {
  ASSERT_EQ(a.num_cells(), b.num_cells()) << what;
  for (int i = 0; i < a.num_cells(); ++i)
    ASSERT_TRUE(a.x[i] == b.x[i] && a.y[i] == b.y[i] && a.vx[i] == b.vx[i] && a.vy[i] == b.vy[i])
        << what << ", cell " << i;
}

const Genome& genome() {
  static const Genome g =
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed6.yaml");
  return g;
}

TEST(PartKeys, EachBackendReadsOnlyTheKeysItDeclares) {
  const Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/chemotaxis.yaml");
  const Components& c = first_party_components();
  for (const FirstPartyPart& part : first_party_parts()) {
    if (part.kind != ANIMAT_PLUGIN_BACKEND) continue;
    const Experiment moved = moved_undeclared(e, part);
    // Both grow the same body under the same controller; only the backend sees `moved`.
    BodySimulation a(e.model, part.backend(e), c.controller("grn", e, genome()));
    BodySimulation b(e.model, part.backend(moved), c.controller("grn", e, genome()));
    a.start_zygote();
    b.start_zygote();
    for (int t = 0; t < 1500; ++t) {
      if (!a.step() | !b.step()) break;
      if (t % 100 == 0) expect_same_state(a.state(), b.state(), std::string(part.name));
    }
    a.mature();
    b.mature();
    for (int t = 0; t < 300; ++t) {
      a.step();
      b.step();
    }
    expect_same_state(a.state(), b.state(), std::string(part.name) + " adult");
  }
}

TEST(PartKeys, EachControllerReadsOnlyTheKeysItDeclares) {
  const Experiment e =
      read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/crossval_pulsating.yaml");
  const Components& c = first_party_components();
  for (const FirstPartyPart& part : first_party_parts()) {
    if (part.kind != ANIMAT_PLUGIN_CONTROLLER) continue;
    const Experiment moved = moved_undeclared(e, part);
    BodySimulation a(e.model, c.backend("native", e), part.controller(e, genome()));
    BodySimulation b(e.model, c.backend("native", e), part.controller(moved, genome()));
    a.start_zygote();
    b.start_zygote();
    for (int t = 0; t < 1000; ++t) {
      if (!a.step() | !b.step()) break;
    }
    expect_same_state(a.state(), b.state(), part.name);
  }
}

TEST(PartKeys, EachTaskReadsOnlyTheKeysItDeclares) {
  const Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/chemotaxis.yaml");
  Evaluation ev;
  ev.displacement = 37.5;
  ev.remaining = {0.0, 12.5, 40.0, 0.0};
  ev.food_steps = {1200, 3000, 3000, 800};
  for (const FirstPartyPart& part : first_party_parts()) {
    if (part.kind != ANIMAT_PLUGIN_TASK) continue;
    const TaskRules a = part.task(e), b = part.task(moved_undeclared(e, part));
    EXPECT_EQ(a.food_tests, b.food_tests) << part.name;
    EXPECT_EQ(a.fitness(ev), b.fitness(ev)) << part.name;
  }
}

}  // namespace
}  // namespace animat

// The same bits in every build: a hash of fixed evaluations (every phase: development, test 1,
// the food tests batched) and of 300 steps of each shipped scene on each backend, against the
// values in tests/golden/golden_hashes.txt. CI runs it in the default build (the solver's lane
// loops dispatched at run time) and in a build without dispatch; a change that alters results
// (a kernel, a force law, a default) updates that file in the same change, with the figures it
// affects re-measured.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "base/lane_dispatch.h"
#include "engine/config/experiment.h"
#include "engine/evaluation/evaluator.h"
#include "engine/evaluation/experiment_scene.h"
#include "engine/model/ordered_sum.h"
#include "genome/genome_file.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

// FNV-1a over the bit patterns of the values.
class Hash {
 public:
  void add(std::uint64_t v) {
    for (int b = 0; b < 8; ++b) {
      h_ ^= (v >> (8 * b)) & 0xff;
      h_ *= 0x100000001b3ull;
    }
  }
  void add(double v) { add(std::bit_cast<std::uint64_t>(v)); }
  std::string hex() const {
    std::ostringstream s;
    s << std::hex << h_;
    return s.str();
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::map<std::string, std::string> stored() {
  std::ifstream in(ANIMAT_SOURCE_DIR "/tests/golden/golden_hashes.txt");
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string name, value;
    row >> name >> value;
    out[name] = value;
  }
  return out;
}

void expect_stored(const std::string& name, const Hash& h) {
  static const std::map<std::string, std::string> values = stored();
  const auto it = values.find(name);
  ASSERT_NE(it, values.end()) << "no stored hash for " << name << "; this build gives\n"
                              << name << " " << h.hex();
  EXPECT_EQ(it->second, h.hex()) << "this build gives\n" << name << " " << h.hex();
}

// A shipped champion evaluated under the experiment it was evolved under, at its evaluation
// seed: fitness and every term, to the bit.
void check_champion(const std::string& genome_name) {
  const fs::path file =
      fs::path(ANIMAT_SOURCE_DIR "/experiments/genomes") / (genome_name + ".yaml");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  GenomeOrigin origin;
  const Genome g = parse_genome(text.str(), file.string(), &origin);
  std::string experiment;
  std::uint64_t seed = 0;
  for (const auto& [k, v] : origin) {
    if (k == "experiment") experiment = v;
    if (k == "evaluation_seed") seed = std::stoull(v);
  }
  const Experiment e = read_experiment_file(file.parent_path() / experiment);
  const auto parts = first_party_components().parts(e);
  const Evaluation ev = evaluate(g, e, *parts, seed);
  ASSERT_TRUE(ev.viable) << ev.reason;
  Hash h;
  h.add(ev.fitness);
  h.add(ev.displacement);
  for (int n = 0; n < kNumFoodTests; ++n) {
    h.add(ev.remaining[n]);
    h.add(static_cast<std::uint64_t>(ev.food_steps[n]));
  }
  h.add(static_cast<std::uint64_t>(ev.simulated_steps));
  expect_stored("evaluation/" + genome_name, h);
}

// ctest runs this file also with ANIMAT_LANE_TARGET=v3 and =build, so that every version of the
// dispatched loops this machine can run is checked against the same hashes.
TEST(Golden, TheLaneTargetIsTheOneAskedFor) {
  const char* asked = std::getenv("ANIMAT_LANE_TARGET");
  if (!asked) GTEST_SKIP() << "no ANIMAT_LANE_TARGET: the best the CPU runs";
  const std::string a = asked;
  if (a == "build") {
    EXPECT_EQ(lane_target(), LaneTarget::kBuild);
  }
  if (a == "v3") {
    EXPECT_LE(lane_target(), LaneTarget::kV3);
  }
}

TEST(Golden, ShippedChampionsEvaluateToTheStoredBits) {
  for (const char* g : {"chemotactic_seed2", "chemotactic_seed6", "chemotactic_seed9"})
    check_champion(g);
}

// 300 steps of each shipped cross-validation scene on each backend: every cell's position and
// velocity, and the centre of mass, after each step (the embryo grows from 1 to 28 cells, so
// the means cover bodies of every size the vector widths round differently).
TEST(Golden, ShippedScenesStepToTheStoredBits) {
  for (const char* name : {"crossval_embryo", "crossval_pulsating", "crossval_stiff"}) {
    const Experiment e = read_experiment_file(fs::path(ANIMAT_SOURCE_DIR "/experiments") /
                                              (std::string(name) + ".yaml"));
    const auto& components = first_party_components();
    for (const char* backend : {"native", "box2d"}) {
      BodySimulation sim = start_scene(e, backend, components);
      Hash h;
      for (int step = 0; step < 300; ++step) {
        advance_scene(sim, e.model);
        const StateView s = sim.state();
        h.add(static_cast<std::uint64_t>(s.num_cells()));
        for (int i = 0; i < s.num_cells(); ++i)
          for (double v : {s.x[i], s.y[i], s.vx[i], s.vy[i]}) h.add(v);
        h.add(ordered_mean(s.x));
        h.add(ordered_mean(s.y));
      }
      expect_stored(std::string("scene/") + name + "/" + backend, h);
    }
  }
}

}  // namespace
}  // namespace animat

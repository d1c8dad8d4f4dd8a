// The robustness sweep on a shipped turner, on few placements: at size 0 every draw is the
// intact body's assay (the draws differ only in perturbation.seed, which nothing then uses);
// damage changes it; bad sweeps are refused with the key named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "engine/studies/robustness.h"
#include "genome/genome_file.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

struct Turner {
  Genome genome;
  Experiment experiment;
  std::uint64_t seed = 0;
};

Turner turner() {
  const std::filesystem::path file =
      ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed2.yaml";
  GenomeOrigin origin;
  Turner t;
  t.genome = parse_genome(read_file(file, 1 << 20), file.string(), &origin);
  for (const auto& [k, v] : origin) {
    if (k == "experiment") t.experiment = read_experiment_file(file.parent_path() / v);
    if (k == "evaluation_seed") t.seed = std::stoull(v);
  }
  return t;
}

AssayParams few_placements() {
  AssayParams a;
  a.placements = 4;
  a.forage_tests = 1;
  return a;
}

TEST(Robustness, SizeZeroRepeatsTheIntactAssayAndDamageChangesIt) {
  const Turner t = turner();
  const Components& c = first_party_components();
  const AssayParams a = few_placements();
  const Robustness r = run_robustness(t.genome, t.experiment, c, t.seed, a,
                                      {"perturbation.dead_cells", {"0", "6"}, 2});
  ASSERT_EQ(r.levels.size(), 2u);
  const Assay intact = run_assay(t.genome, t.experiment, c, t.seed, a);
  const double reach = 0.5 * (intact.sides[0].reach_signal + intact.sides[1].reach_signal);
  const RobustnessLevel& zero = r.levels[0];
  for (int d = 0; d < 2; ++d) {
    EXPECT_EQ(zero.reach_signal[d], reach);
    EXPECT_EQ(zero.turn_signal[d],
              0.5 * (intact.sides[0].turn_signal + intact.sides[1].turn_signal));
  }
  EXPECT_EQ(zero.signal.lo, zero.signal.hi);
  EXPECT_EQ(zero.chemotactic, 2 * intact.chemotactic);
  // Half the cells dead: the draws kill different cells, and the turn is not the intact one.
  const RobustnessLevel& dead = r.levels[1];
  EXPECT_EQ(dead.size, 6.0);
  EXPECT_NE(dead.turn_signal[0], zero.turn_signal[0]);
  EXPECT_NE(dead.turn_signal[0], dead.turn_signal[1]);
  EXPECT_LE(dead.signal.lo, dead.signal.mean);
  EXPECT_LE(dead.signal.mean, dead.signal.hi);
  const std::string table = robustness_table(r);
  EXPECT_NE(table.find("perturbation.dead_cells: 2 draws per size (perturbation.seed 0 to 1)"),
            std::string::npos)
      << table;
  const std::string csv = robustness_csv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2) << csv;
  const std::string svg = robustness_svg(r, "t");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("turn with the signal"), std::string::npos);
}

TEST(Robustness, ABadSweepNamesWhatIsWrong) {
  const Experiment e = turner().experiment;
  const auto problem = [&](const RobustnessParams& r) {
    try {
      check_robustness_params(e, r);
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string();
  };
  EXPECT_NE(problem({"perturbation.seed", {"1"}, 2}).find("the draws set it"), std::string::npos);
  EXPECT_NE(problem({"perturbation.dead_cells", {"-1"}, 2}).find("perturbation.dead_cells"),
            std::string::npos);
  EXPECT_NE(problem({"perturbation.no_such", {"1"}, 2}).find("no_such"), std::string::npos);
  EXPECT_NE(problem({"perturbation.sensing", {"surface"}, 2}).find("a size is a number"),
            std::string::npos);
  EXPECT_NE(problem({"perturbation.dead_cells", {"1"}, 0}).find("draws 0"), std::string::npos);
  EXPECT_NE(problem({"perturbation.dead_cells", {}, 2}).find("no values"), std::string::npos);
  EXPECT_EQ(problem({"perturbation.exchange", {"true", "false"}, 1}), "");
}

}  // namespace
}  // namespace animat

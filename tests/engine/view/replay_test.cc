// The replay re-simulates an evaluation without changing it, records what the viewer needs,
// and embeds it losslessly in the page.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cstring>

#include "engine/config/embedded_experiments.h"
#include "engine/evaluation/evaluator.h"
#include "engine/evolution/evolution.h"
#include "engine/view/replay_html.h"
#include "genome/genome_file.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

Experiment short_quick() {
  Experiment e = parse_experiment(kQuickExperiment, "quick", ".");
  e.model.development.steps = 400;
  e.model.tests.locomotion_steps = 300;
  e.model.tests.food_steps = 250;
  e.model.tests.actuation_window = 1.0;  // the embryo's actuation fades before test 1 ends
  return e;
}

Genome embryo() {
  return read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/embryo_1015.yaml");
}

std::vector<std::uint8_t> unbase64(const std::string& s) {
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char ch : s) {
    if (ch == '=') break;
    const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    acc = acc << 6 | static_cast<std::uint32_t>(std::strchr(digits, ch) - digits);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>(acc >> bits & 0xff));
    }
  }
  return out;
}

std::vector<float> floats(const std::string& s) {
  const std::vector<std::uint8_t> b = unbase64(s);
  std::vector<float> f(b.size() / sizeof(float));
  std::memcpy(f.data(), b.data(), f.size() * sizeof(float));
  return f;
}

TEST(Replay, ReproducesTheEvaluationItRecords) {
  const Experiment e = short_quick();
  for (const std::uint64_t seed : {0ull, 12345ull}) {
    const Evaluation plain = evaluate(embryo(), e, first_party_components(), seed);
    const Replay r = record_replay(embryo(), e, first_party_components(), seed, 7);
    ASSERT_TRUE(plain.viable) << plain.reason;
    EXPECT_EQ(r.evaluation.fitness, plain.fitness);
    EXPECT_EQ(r.evaluation.displacement, plain.displacement);
    EXPECT_EQ(r.evaluation.remaining, plain.remaining);
    EXPECT_EQ(r.evaluation.food_steps, plain.food_steps);
    EXPECT_EQ(r.evaluation.simulated_steps, plain.simulated_steps);
  }
}

TEST(Replay, ChampionsEvaluationSeedReproducesItsRecordedFitness) {
  Experiment e = short_quick();
  e.ga.population = 6;
  e.ga.max_generations = 2;
  const Evolution evo(e, first_party_components());
  EvolutionState s;
  evo.start(s);
  evo.next(s);
  evo.next(s);
  ASSERT_TRUE(s.champion.eval.viable);
  const Replay r =
      record_replay(s.champion.genome, e, first_party_components(), s.champion.eval_seed, 10);
  EXPECT_EQ(r.evaluation.fitness, s.champion.eval.fitness);
  const Replay other =
      record_replay(s.champion.genome, e, first_party_components(), s.champion.eval_seed + 1, 10);
  EXPECT_NE(other.phases[2].food->x, r.phases[2].food->x);  // the seed is what places food
}

TEST(Replay, RecordsEveryPhaseFromItsFirstToItsLastState) {
  const Experiment e = short_quick();
  const int stride = 7;
  const Replay r = record_replay(embryo(), e, first_party_components(), 3, stride);
  ASSERT_EQ(r.phases.size(), 6u);
  EXPECT_EQ(r.phases[0].name, "development");
  EXPECT_EQ(r.phases[1].name, "test 1");
  EXPECT_EQ(r.phases[5].name, "test 5");
  const std::size_t channels = r.channels.names.size();
  EXPECT_EQ(channels, r.channels.max.size());
  EXPECT_GT(channels, 10u);  // inputs, kept products and outputs of the GRN
  EXPECT_EQ(r.channels.names.front(), "input morphogen0");
  EXPECT_EQ(r.channels.names.back(), "output expansion");
  for (const ReplayPhase& p : r.phases) {
    SCOPED_TRACE(p.name);
    const int length = p.name == "development" ? e.model.development.steps
                       : p.name == "test 1"    ? e.model.tests.locomotion_steps
                                               : p.step.back();
    EXPECT_EQ(p.step.front(), 0);
    EXPECT_EQ(p.step.back(), length);
    EXPECT_EQ(p.frames(), (length + stride - 1) / stride + 1);
    EXPECT_EQ(p.food.has_value(), p.name != "development" && p.name != "test 1");
    EXPECT_FALSE(p.summary.empty());
    int total = 0;
    for (int f = 0; f < p.frames(); ++f) {
      EXPECT_EQ(p.first[f], total);
      total += p.cells[f];
      ASSERT_LT(p.topology[f], static_cast<int>(p.topologies.size()));
      for (const int c : p.topologies[p.topology[f]].springs) EXPECT_LT(c, p.cells[f]);
    }
    EXPECT_EQ(p.x.size(), static_cast<std::size_t>(total));
    EXPECT_EQ(p.activation.size(), static_cast<std::size_t>(total));
    EXPECT_EQ(p.state.size(), total * channels);
    for (const float a : p.activation) {
      EXPECT_GE(a, -1.0f);
      EXPECT_LE(a, 1.0f);
    }
  }
  const ReplayPhase& dev = r.phases[0];
  EXPECT_EQ(dev.cells.front(), 1);  // the zygote
  EXPECT_EQ(dev.cells.back(), r.evaluation.cells);
  EXPECT_GT(dev.topologies.size(), 2u);  // the layout changes as cells divide
  EXPECT_TRUE(dev.topologies[dev.topology.front()].chambers.empty());
  // Development ends with maturation: its last frame has the adult's frozen layout.
  ASSERT_EQ(r.phases[1].topologies.size(), 1u);
  EXPECT_EQ(dev.topologies[dev.topology.back()], r.phases[1].topologies[0]);
  // The adult's first frame is development's last state.
  EXPECT_EQ(std::vector(r.phases[1].x.begin(), r.phases[1].x.begin() + dev.cells.back()),
            std::vector(dev.x.end() - dev.cells.back(), dev.x.end()));
}

TEST(Replay, ShowsEveryPhaseOfAGenomeThatFailsViability) {
  Genome one;  // a single promoter: no path from an input to an output, check (i)
  one.elements.push_back({});
  const Replay r = record_replay(one, short_quick(), first_party_components(), 3, 50);
  EXPECT_FALSE(r.evaluation.viable);
  EXPECT_NE(r.evaluation.reason.find("(i)"), std::string::npos) << r.evaluation.reason;
  EXPECT_EQ(r.phases.size(), 6u);
  EXPECT_EQ(r.phases[0].cells.back(), 1);
}

TEST(Replay, PageEmbedsTheRecordingLosslessly) {
  Replay r = record_replay(embryo(), short_quick(), first_party_components(), 3, 25);
  r.title = "a </script> title \"quoted\"";
  const std::string page = replay_html(r);
  EXPECT_EQ(page.find("/*ANIMAT_REPLAY_DATA*/"), std::string::npos);
  const std::string open = "<script id=\"animat-replay\" type=\"application/json\">";
  const std::size_t begin = page.find(open) + open.size();
  const std::size_t end = page.find("</script>", begin);
  ASSERT_NE(begin, std::string::npos);
  const std::string json = page.substr(begin, end - begin);
  EXPECT_EQ(json, replay_json(r));           // the title's "</script>" did not close the element
  const YAML::Node root = YAML::Load(json);  // JSON is YAML
  EXPECT_EQ(root["format"].as<std::string>(), "animat-replay");
  EXPECT_EQ(root["title"].as<std::string>(), r.title);
  EXPECT_EQ(root["fitness"]["replayed"].as<double>(), r.evaluation.fitness);
  EXPECT_TRUE(root["fitness"]["recorded"].IsNull());
  ASSERT_EQ(root["phases"].size(), r.phases.size());
  for (std::size_t k = 0; k < r.phases.size(); ++k) {
    const YAML::Node frames = root["phases"][k]["frames"];
    EXPECT_EQ(floats(frames["x"].as<std::string>()), r.phases[k].x);
    EXPECT_EQ(floats(frames["activation"].as<std::string>()), r.phases[k].activation);
    EXPECT_EQ(unbase64(frames["grn"].as<std::string>()), r.phases[k].state);
    EXPECT_EQ(frames["step"].as<std::vector<int>>(), r.phases[k].step);
  }
}

}  // namespace
}  // namespace animat

// The experiment across the plugin boundary: every key both ways without loss, list keys that
// change what a plugin does, and keys a plugin cannot take refused with their place.
#include <gtest/gtest.h>

#include <filesystem>

#include "base/input_error.h"
#include "engine/evaluation/experiment_scene.h"
#include "plugins/first_party.h"
#include "plugins/plugin_config.h"
#include "plugins/plugin_registry.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> experiment_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(ANIMAT_SOURCE_DIR "/experiments"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Every experiment of experiments/, with lists and texts set away from their defaults, comes
// back from the plugin side as the host has it: every key of the schema, the same value.
TEST(PluginConfig, EveryKeyCrossesWithoutLoss) {
  const std::vector<fs::path> files = experiment_files();
  ASSERT_GE(files.size(), 6u);
  for (const fs::path& file : files) {
    Experiment e = read_experiment_file(file);
    apply_overrides(e, {"scene.waveform.phase=[0, 0.5, 0.25]", "crossval.horizons=[3, 30]",
                        "development.morphogens.angles_deg=[10, 130, 250]",
                        "plugin_dirs=[/opt/a, /opt/b]", "name=with lists"});
    const PluginConfig config(e, {"*"});
    const Experiment back = experiment_from_config(config.get());
    EXPECT_EQ(experiment_to_yaml(back), experiment_to_yaml(e)) << file;
    EXPECT_EQ(back.scene.waveform.phase, (std::vector<double>{0, 0.5, 0.25}));
  }
}

// scene.waveform.phase, a list, reaches the waveform controller through the ABI: the body swims
// another way with the cells out of phase, and exactly as the built-in waveform makes it swim.
TEST(PluginConfig, AListKeyChangesWhatThePluginDoes) {
  PluginRegistry r;
  r.load({ANIMAT_ABI_PLUGIN_DIR});
  const auto distance = [](const Experiment& e, const Components& c) {
    BodySimulation sim = start_scene(e, e.backend, c);
    const double x0 = sim.state().x.mean(), y0 = sim.state().y.mean();
    for (int t = 0; t < 600; ++t) sim.step();
    return std::hypot(sim.state().x.mean() - x0, sim.state().y.mean() - y0);
  };
  Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/crossval_pulsating.yaml");
  Experiment x = e;
  x.scene.controller = "waveform_abi";
  const double in_phase = distance(x, r);
  apply_overrides(e, {"scene.waveform.phase=[0, 0.5, 0.25]"});
  apply_overrides(x, {"scene.waveform.phase=[0, 0.5, 0.25]"});
  const double out_of_phase = distance(x, r);
  EXPECT_GT(std::abs(out_of_phase - in_phase), 1.0) << in_phase << " u against " << out_of_phase;
  EXPECT_EQ(out_of_phase, distance(e, first_party_components()));
}

// A host key the plugin side does not know is reported with the key, never ignored.
TEST(PluginConfig, AKeyThePluginDoesNotKnowIsReported) {
  const Experiment e;
  const PluginConfig config(e, {"*"});
  animat_config shifted = *config.get();
  shifted.key_at = [](const animat_config*, int i) -> const char* {
    return i == 0 ? "physics.warp_drive" : nullptr;
  };
  try {
    experiment_from_config(&shifted);
    FAIL() << "not refused";
  } catch (const ConfigKeyError& err) {
    EXPECT_EQ(err.key, "physics.warp_drive");
  }
}

}  // namespace
}  // namespace animat

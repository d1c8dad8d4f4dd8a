// Viability (iii) counts over the last tests.actuation_window of test 1: a body that actuates
// after maturation and then holds still fails it, a body that keeps pulsating passes, whether
// (iii) is decided ahead from the controller or from the simulated test.
#include <gtest/gtest.h>

#include "engine/evaluation/evaluation_locomotion.h"
#include "engine/evaluation/evaluator.h"
#include "tests/engine/evaluation/prescribed_bodies.h"

namespace animat {
namespace {

using testing::PulseThenStill;
using testing::WithPrescribed;

// The pulsating swimmer's body and waveform, test 1 of 2,000 steps, no food tests.
Experiment pulsating(const std::string& controller) {
  Experiment e;
  e.task = "locomotion";
  e.scene.start = SceneStart::kBody;
  e.scene.rows = {3, 3, 3, 2, 2, 1};
  e.scene.controller = controller;
  e.scene.waveform.period = 20;
  e.scene.waveform.rise_fraction = 0.15;
  e.scene.waveform.amplitude = 0.5;
  e.model.tests.locomotion_steps = 2000;
  return e;
}

// "settles": pulsates over the first 1,200 steps of test 1, then holds still.
const WithPrescribed parts({{"settles", [](const Experiment& e) {
                               return std::make_unique<PulseThenStill>(
                                   e.scene.waveform, 1200, e.model.development.max_cells);
                             }}});

Evaluation evaluated(Experiment e, double window, bool precheck) {
  e.model.tests.actuation_window = window;
  e.model.skips.actuation_precheck = precheck;
  return evaluate({}, e, parts, 1);
}

TEST(Viability, TheWindowIsTheLastShareOfTestOne) {
  ModelParams p;
  p.tests.locomotion_steps = 2000;
  p.tests.actuation_window = 0.25;
  EXPECT_EQ(actuation_window_start(p), 1500);
  p.tests.actuation_window = 1.0;
  EXPECT_EQ(actuation_window_start(p), 0);
  p.tests.actuation_window = 1e-9;  // at least the last step
  EXPECT_EQ(actuation_window_start(p), 1999);
}

TEST(Viability, ABodyThatStopsActuatingAfterItsFirstStrokesFailsIii) {
  for (const bool precheck : {true, false}) {
    const Evaluation late = evaluated(pulsating("settles"), 0.25, precheck);
    EXPECT_FALSE(late.viable) << precheck;
    EXPECT_NE(late.reason.find("(iii)"), std::string::npos) << late.reason;
    // Counted over all of test 1, the strokes before it stopped would pass it.
    const Evaluation whole = evaluated(pulsating("settles"), 1.0, precheck);
    EXPECT_TRUE(whole.viable) << whole.reason;
    EXPECT_GT(whole.displacement, 0.0);
  }
}

TEST(Viability, APulsatingBodyPassesIii) {
  for (const bool precheck : {true, false}) {
    const Evaluation e = evaluated(pulsating("waveform"), 0.25, precheck);
    EXPECT_TRUE(e.viable) << e.reason;
    EXPECT_GT(e.fitness, 0.0);
  }
}

}  // namespace
}  // namespace animat

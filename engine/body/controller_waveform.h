// A prescribed-waveform controller: drives each cell's actuation e - c from a periodic
// waveform instead of the GRN, so physics can be tested and cross-validated without evolution.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace animat {

enum class WaveShape : std::uint8_t {
  kRamp,  // linear rise over rise_fraction of the period, linear fall over the rest
  kSine,  // smooth: the ramp's timing through a cosine profile (no kinks)
};

struct WaveformParams {
  double period = 60.0;
  double rise_fraction = 0.5;  // 1/6 is fast expansion / slow contraction
  double amplitude = 1.0;
  WaveShape shape = WaveShape::kRamp;
  std::vector<double> phase;

  // The one description of the keys (scene.waveform.*).
  template <typename Keys>
  void describe(Keys& k) {
    k("period", period, "steps", "period of the pulsation", 1e-9);
    k("rise_fraction", rise_fraction, "",
      "fraction of the period spent expanding; < 0.5 = fast expansion, slow contraction", 1e-6,
      1 - 1e-6);
    k("amplitude", amplitude, "", "e - c swings between -amplitude and +amplitude", 0, 1);
    k.choice("shape", shape, {"ramp", "sine"}, "ramp: piecewise linear; sine: same timing, smooth");
    k("phase", phase, "periods", "phase per cell (cycled); empty: all in phase");
  }
};

// e - c at time t (steps) for a cell with the given phase (periods).
double waveform_value(const WaveformParams& p, double t, double phase);

// act[i] = e_i - c_i of every cell at the given step. No allocation.
void waveform_activation(const WaveformParams& p, int step, std::span<double> act);

}  // namespace animat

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
  double period = 60.0;        // steps
  double rise_fraction = 0.5;  // fraction of the period during which e - c rises (expansion);
                               // 1/6 is fast expansion / slow contraction
  double amplitude = 1.0;      // e - c swings between -amplitude and +amplitude (at most 1)
  WaveShape shape = WaveShape::kRamp;
  std::vector<double> phase;  // per cell, in periods; empty means all cells in phase
};

// e - c at time t (steps) for a cell with the given phase (periods).
double waveform_value(const WaveformParams& p, double t, double phase);

// act[i] = e_i - c_i of every cell at the given step. No allocation.
void waveform_activation(const WaveformParams& p, int step, std::span<double> act);

}  // namespace animat

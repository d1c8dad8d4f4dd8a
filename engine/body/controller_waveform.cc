#include "engine/body/controller_waveform.h"

#include <cmath>
#include <numbers>

namespace animat {

double waveform_value(const WaveformParams& p, double t, double phase) {
  double u = t / p.period + phase;
  u -= std::floor(u);  // position in the cycle, [0, 1)
  const double r = p.rise_fraction;
  // Progress from -1 (fully contracted) to +1 (fully expanded) and back.
  const double ramp = u < r ? -1.0 + 2.0 * u / r : 1.0 - 2.0 * (u - r) / (1.0 - r);
  if (p.shape == WaveShape::kRamp) return p.amplitude * ramp;
  const double s = u < r ? u / r : 1.0 + (u - r) / (1.0 - r);  // 0..2 over the cycle
  return -p.amplitude * std::cos(std::numbers::pi * s);
}

void waveform_activation(const WaveformParams& p, int step, std::span<double> act) {
  for (std::size_t i = 0; i < act.size(); ++i)
    act[i] = waveform_value(p, step, p.phase.empty() ? 0.0 : p.phase[i % p.phase.size()]);
}

}  // namespace animat

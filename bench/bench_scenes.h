// Scenes shared by the benchmarks: the reference adult body and a precomputed actuation.
#pragma once

#include <vector>

#include "engine/body/body_file.h"
#include "engine/body/controller_waveform.h"

namespace animat {

inline BodyState reference_body() {
  return read_body_file(ANIMAT_SOURCE_DIR "/experiments/bodies/reference_32.yaml");
}

// Per-cell actuation e - c over one 60-step period of a pulsation with a phase gradient,
// precomputed so that the timed loop holds only the physics.
inline std::vector<std::vector<double>> activation_table(int cells) {
  WaveformParams w;
  w.rise_fraction = 1.0 / 6.0;
  std::vector<std::vector<double>> table(60, std::vector<double>(cells));
  for (int t = 0; t < 60; ++t)
    for (int i = 0; i < cells; ++i) table[t][i] = waveform_value(w, t, 0.02 * i);
  return table;
}

}  // namespace animat

// Parameters of the gene regulatory network (docs/model.md section 2). Concentrations are
// dimensionless; time is in simulation steps (one GRN update per step).
#pragma once

namespace animat {

struct GrnParams {
  // Affinity w = s_a * s_b * affinity_max * max(0, 1 - d / affinity_distance).
  double affinity_max = 1.0;       // largest |weight|, reached when two points coincide
  double affinity_distance = 2.0;  // coordinate distance beyond which the affinity is 0;
                                   // larger gives denser networks
  double dt = 0.1;              // GRN integration step (steps); larger reacts faster, less smoothly
  double decay = 1.0;           // spontaneous degradation rate lambda (1/time)
  double tf_max = 1.0;          // max concentration of a transcription factor [paper]
  double diffusive_max = 10.0;  // max concentration of a diffusive product [paper]
  double output_max = 1.0;      // max concentration of an output
};

}  // namespace animat

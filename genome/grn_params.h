// Parameters of the gene regulatory network (docs/model.md section 2). Concentrations are
// dimensionless; time is in simulation steps (one GRN update per step).
#pragma once

namespace animat {

// describe() is the one description of the fields (key, unit, meaning, range), which the
// experiment schema reads and `animat config --defaults` prints (section grn).
struct GrnParams {
  // Affinity w = s_a * s_b * affinity_max * max(0, 1 - d / affinity_distance).
  double affinity_max = 1.0;
  double affinity_distance = 2.0;
  double dt = 0.1;
  double decay = 1.0;
  double tf_max = 1.0;
  double diffusive_max = 10.0;
  double output_max = 1.0;

  template <typename Keys>
  void describe(Keys& k) {
    k("affinity_max", affinity_max, "", "largest |weight|, when two coordinate points coincide", 0);
    k("affinity_distance", affinity_distance, "coordinate units",
      "distance beyond which affinity is 0; larger = denser networks", 1e-9);
    k("dt", dt, "steps", "GRN integration step; larger reacts faster, less smoothly", 1e-9, 1);
    k("decay", decay, "1 / time", "spontaneous degradation rate lambda", 0);
    k("tf_max", tf_max, "", "max concentration of a transcription factor [paper]", 1e-9);
    k("diffusive_max", diffusive_max, "", "max concentration of a diffusive product [paper]", 1e-9);
    k("output_max", output_max, "", "max concentration of an output", 1e-9);
  }
};

}  // namespace animat

#include "engine/evaluation/experiment_scene.h"

#include <fmt/format.h>

#include "base/input_error.h"
#include "engine/body/body_file.h"
#include "engine/body/body_shapes.h"
#include "engine/body/controller_grn.h"
#include "genome/genome_file.h"

namespace animat {

std::unique_ptr<CellController> make_grn_controller(const Network& net, const ModelParams& p) {
  const int max_cells = p.development.max_cells;
  // A planar graph on n points has at most 3n - 6 edges.
  return std::make_unique<GrnController<float>>(net, max_cells, p.diffusion, 3 * max_cells,
                                                p.skips);
}

std::unique_ptr<CellController> make_scene_controller(const Experiment& e, const Components& c) {
  // A controller that reads a genome (the GRN, or a plugin's) is given the scene's.
  if (!e.scene.genome.empty())
    return c.controller(e.scene.controller, e, read_genome_file(e.resolve(e.scene.genome)));
  if (e.scene.controller == "grn")
    throw InputError(fmt::format(
        "{}: scene.genome: missing (the GRN controller needs a genome file)", e.source));
  return c.controller(e.scene.controller, e, Genome{});
}

BodyState scene_body(const Experiment& e) {
  if (e.scene.body.empty()) return rows_body(e.scene.rows, e.scene.row_spacing);
  // Checked with the experiment too; the file may have changed since.
  BodyState body = read_body_file(e.resolve(e.scene.body));
  if (body.num_cells() > e.model.development.max_cells)
    throw InputError(
        fmt::format("{}: scene.body: {} has {} cells, more than "
                    "development.max_cells ({})",
                    e.location("scene.body"), e.resolve(e.scene.body).string(), body.num_cells(),
                    e.model.development.max_cells));
  return body;
}

BodySimulation start_scene(const Experiment& e, std::string_view backend, const Components& c) {
  BodySimulation sim(e.model, c.backend(backend, e), make_scene_controller(e, c));
  if (e.scene.start == SceneStart::kZygote) {
    sim.start_zygote();
  } else {
    sim.start_adult(scene_body(e));
  }
  return sim;
}

bool grow_body(BodySimulation& sim, const Experiment& e) {
  if (e.scene.start != SceneStart::kZygote) {
    sim.start_adult(scene_body(e));
    return true;
  }
  sim.start_zygote();
  return sim.develop();
}

bool advance_scene(BodySimulation& sim, const ModelParams& p) {
  if (sim.developing() && sim.steps_done() >= p.development.steps) sim.mature();
  return sim.step();
}

}  // namespace animat

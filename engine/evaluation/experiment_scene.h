// Builds the simulation an experiment describes: its controller (GRN of the genome file, or the
// prescribed waveform) and its starting body (a zygote, a body file or rows of cells), on any
// physics backend.
#pragma once

#include <functional>
#include <memory>
#include <string_view>

#include "engine/body/body_simulation.h"
#include "engine/config/experiment.h"
#include "engine/evaluation/components.h"
#include "engine/model/physics_backend.h"
#include "genome/grn_network.h"

namespace animat {

// The GRN controller of a decoded network (float GRN state, the evaluation's precision).
std::unique_ptr<CellController> make_grn_controller(const Network& net, const ModelParams& p);

// The scene's controller; the GRN reads scene.genome.
std::unique_ptr<CellController> make_scene_controller(const Experiment& e, const Components& c);

// The starting body of a `start: body` scene.
BodyState scene_body(const Experiment& e);

// A simulation of the scene on the named backend, started (zygote or adult body).
BodySimulation start_scene(const Experiment& e, std::string_view backend, const Components& c);

// Starts `sim` on the experiment's body and grows it to the adult: a zygote developed and
// matured, or the body of a `start: body` scene. False if the guard stopped the development.
bool grow_body(BodySimulation& sim, const Experiment& e);

// One step of a scene: a developing body matures after development.steps steps.
bool advance_scene(BodySimulation& sim, const ModelParams& p);

}  // namespace animat

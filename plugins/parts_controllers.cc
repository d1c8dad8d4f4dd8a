// Controllers "grn" (the genome's gene regulatory network) and "waveform" (the prescribed
// waveform of scene.waveform, one phase per cell).
#include "engine/body/controller_waveform_cells.h"
#include "engine/evaluation/experiment_scene.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

std::unique_ptr<CellController> make_grn(const Experiment& e, const Genome& g) {
  return make_grn_controller(decode(g, e.model.grn, e.model.skips.prune_grn), e.model);
}

std::unique_ptr<CellController> make_waveform(const Experiment& e, const Genome&) {
  return std::make_unique<WaveformController>(e.scene.waveform, e.model.development.max_cells);
}

const char* const kGrnKeys[] = {"grn.*",
                                "diffusion.rate",
                                "development.max_cells",
                                "skips.prune_grn",
                                "skips.silent_inputs",
                                "skips.diffusive_products_only",
                                nullptr};
const char* const kWaveformKeys[] = {"scene.waveform.*", "development.max_cells", nullptr};

const FirstPartyPart kParts[] = {
    {"grn", ANIMAT_PLUGIN_CONTROLLER,
     "the genome's gene regulatory network, float state, diffusive products along the springs",
     kGrnKeys, nullptr, &make_grn},
    {"waveform", ANIMAT_PLUGIN_CONTROLLER,
     "prescribed periodic expansion/contraction with a phase per cell, no division", kWaveformKeys,
     nullptr, &make_waveform}};

}  // namespace

std::span<const FirstPartyPart> controller_parts() {
  return kParts;
}

}  // namespace animat

// Plugins "grn" and "waveform" (controllers): the genome's gene regulatory network, and the
// prescribed waveform of scene.waveform (engine/).
#include "engine/controller_waveform_cells.h"
#include "engine/experiment_scene.h"
#include "plugins/plugin_export.h"

namespace animat {
namespace {

std::unique_ptr<CellController> make_grn(const Experiment& e, const Genome& g) {
  return make_grn_controller(decode(g, e.model.grn, e.skips.prune_grn), e.model);
}

// Phases per cell are a list, which plugin configs do not carry: all cells pulse in phase.
std::unique_ptr<CellController> make_waveform(const Experiment& e, const Genome&) {
  return std::make_unique<WaveformController>(e.scene.waveform, e.model.development.max_cells);
}

const char* const kGrnKeys[] = {"grn.*", "diffusion.rate", "development.max_cells", nullptr};
const char* const kWaveformKeys[] = {"scene.waveform.period", "scene.waveform.rise_fraction",
                                     "scene.waveform.amplitude", "scene.waveform.shape", nullptr};

const animat_plugin_descriptor kGrn{ANIMAT_PLUGIN_ABI_VERSION,
                                    "grn",
                                    ANIMAT_PLUGIN_CONTROLLER,
                                    "the genome's gene regulatory network, float state, "
                                    "diffusive products along the springs",
                                    kGrnKeys,
                                    nullptr,
                                    controller_api<&make_grn>(),
                                    nullptr};

const animat_plugin_descriptor kWaveform{ANIMAT_PLUGIN_ABI_VERSION,
                                         "waveform",
                                         ANIMAT_PLUGIN_CONTROLLER,
                                         "prescribed periodic expansion/contraction, no division",
                                         kWaveformKeys,
                                         nullptr,
                                         controller_api<&make_waveform>(),
                                         nullptr};

}  // namespace
}  // namespace animat

extern "C" int animat_plugin_register(animat_registrar* r) {
  if (const int rc = r->add(r, &animat::kGrn)) return rc;
  return r->add(r, &animat::kWaveform);
}

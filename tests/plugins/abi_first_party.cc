// The first-party parts exported through the C ABI (plugins/plugin_export.h) under other names,
// so that the tests run real physics, a real GRN and the paper's fitness across the plugin
// boundary: "native_abi" (one world of many lanes), "native_abi_single" (no capability: one
// world per lane, rest lengths computed by the host), "box2d_abi", "grn_abi", "waveform_abi",
// "chemotaxis_abi".
#include <string>
#include <vector>

#include "plugins/plugin_export.h"

namespace animat {
namespace {

const FirstPartyPart& part(const char* name) {
  for (const FirstPartyPart& p : first_party_parts())
    if (std::string(p.name) == name) return p;
  throw std::logic_error(name);
}

std::unique_ptr<PhysicsBackend> native(const Experiment& e) {
  return part("native").backend(e);
}
std::unique_ptr<PhysicsBackend> box2d(const Experiment& e) {
  return part("box2d").backend(e);
}
std::unique_ptr<CellController> grn(const Experiment& e, const Genome& g) {
  return part("grn").controller(e, g);
}
std::unique_ptr<CellController> waveform(const Experiment& e, const Genome& g) {
  return part("waveform").controller(e, g);
}
TaskRules chemotaxis(const Experiment& e) {
  return part("chemotaxis").task(e);
}

int add(animat_registrar* r) {
  const auto descriptor = [](const char* name, const char* like, const animat_backend_api* b,
                             const animat_controller_api* c, const animat_task_api* t) {
    const FirstPartyPart& p = part(like);
    return animat_plugin_descriptor{
        ANIMAT_PLUGIN_ABI_VERSION, name, p.kind, p.description, p.keys, b, c, t};
  };
  const animat_plugin_descriptor all[] = {
      descriptor("native_abi", "native", &BackendExport<&native>::api, nullptr, nullptr),
      descriptor("native_abi_single", "native", &BackendExport<&native, 0>::api, nullptr, nullptr),
      descriptor("box2d_abi", "box2d", &BackendExport<&box2d>::api, nullptr, nullptr),
      descriptor("grn_abi", "grn", nullptr, &ControllerExport<&grn>::api, nullptr),
      descriptor("waveform_abi", "waveform", nullptr, &ControllerExport<&waveform>::api, nullptr),
      descriptor("chemotaxis_abi", "chemotaxis", nullptr, nullptr,
                 &TaskExport<&chemotaxis, kNumFoodTests>::api)};
  for (const animat_plugin_descriptor& d : all)
    if (const int rc = r->add(r, &d)) return rc;
  return 0;
}

}  // namespace
}  // namespace animat

ANIMAT_PLUGIN_EXPORT_ENTRY(animat::add)

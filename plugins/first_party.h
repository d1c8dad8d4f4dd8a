// The first-party parts, one table: backends "native" and "box2d", controllers "grn" and
// "waveform", tasks "chemotaxis" and "locomotion". Each plugin library registers the
// descriptors of its share of the table (plugins/plugin_module.cc); first_party_components()
// calls the same makers in-process, without the plugin boundary (tests, benchmarks).
#pragma once

#include <span>

#include "engine/evaluation/components.h"
#include "plugins/plugin_export.h"

namespace animat {

struct FirstPartyPart {
  const animat_plugin_descriptor* descriptor;  // what its plugin library registers
  // The maker of the descriptor's kind (the others are null), the one its callbacks call.
  BackendMaker backend = nullptr;
  ControllerMaker controller = nullptr;
  TaskMaker task = nullptr;
};

// Each plugin library's share of the table.
std::span<const FirstPartyPart> native_parts();      // animat_backend_native
std::span<const FirstPartyPart> box2d_parts();       // animat_backend_box2d
std::span<const FirstPartyPart> controller_parts();  // animat_controllers
std::span<const FirstPartyPart> task_parts();        // animat_tasks

// The whole table in-process. Unknown names throw InputError naming the known ones.
const Components& first_party_components();

}  // namespace animat

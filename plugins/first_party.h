// The first-party parts, built into the program: backends "native" and "box2d", controllers
// "grn" and "waveform", tasks "chemotaxis" and "locomotion". Each is a C++ maker called
// in-process, with the keys it reads declared once here (a test proves that a part reads no
// other key). The plugin registry (plugins/plugin_registry.h) holds them beside the plugins it
// loads.
#pragma once

#include <memory>
#include <span>

#include "engine/evaluation/components.h"
#include "plugins/animat_plugin.h"

namespace animat {

using BackendMaker = std::unique_ptr<PhysicsBackend> (*)(const Experiment&);
using ControllerMaker = std::unique_ptr<CellController> (*)(const Experiment&, const Genome&);
using TaskMaker = TaskRules (*)(const Experiment&);

struct FirstPartyPart {
  const char* name;
  animat_plugin_kind kind;
  const char* description;
  // The experiment keys it reads (a pattern ending in '*' takes every key it begins),
  // NULL-terminated.
  const char* const* keys;
  // The maker of its kind (the others are null).
  BackendMaker backend = nullptr;
  ControllerMaker controller = nullptr;
  TaskMaker task = nullptr;
};

// Each source folder's share of the table, and the whole table.
std::span<const FirstPartyPart> native_parts();      // physics_native/
std::span<const FirstPartyPart> box2d_parts();       // physics_box2d/
std::span<const FirstPartyPart> controller_parts();  // the GRN and the waveform
std::span<const FirstPartyPart> task_parts();        // chemotaxis and locomotion
std::span<const FirstPartyPart> first_party_parts();

// The first-party parts alone, no plugin loaded. Unknown names throw InputError naming the
// known ones.
const Components& first_party_components();

}  // namespace animat

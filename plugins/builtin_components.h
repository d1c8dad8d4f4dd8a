// The first-party parts without dlopen: native and Box2D backends, GRN and waveform
// controllers, chemotaxis and locomotion tasks, built in-process (tests and benchmarks). The
// first-party plugins wrap exactly these.
#pragma once

#include "engine/components.h"

namespace animat {

const Components& builtin_components();

}  // namespace animat

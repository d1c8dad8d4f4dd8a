// A replay as one self-contained HTML page: the viewer (engine/view/replay_viewer.html, compiled
// in) with the recording embedded as JSON (docs/replay_format.md).
#pragma once

#include <string>

#include "engine/view/replay.h"

namespace animat {

std::string replay_json(const Replay& r);
std::string replay_html(const Replay& r);

}  // namespace animat

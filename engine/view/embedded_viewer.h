// The replay viewer page, compiled into the binary so that `animat replay` needs no files.
#pragma once

#include <string_view>

namespace animat {

extern const std::string_view kReplayViewerHtml;  // engine/view/replay_viewer.html

}  // namespace animat

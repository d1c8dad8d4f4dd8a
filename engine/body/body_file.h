// Body files: cell positions of an adult body, for scenes that start without development.
//
//   format: animat-body
//   version: 1
//   cells:          # x, y in u
//     - [0, -32]
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "engine/model/body_scene.h"

namespace animat {

inline constexpr int kBodyFormatVersion = 1;

std::string body_to_yaml(const BodyState& body);
void write_body_file(const std::filesystem::path& path, const BodyState& body);
// Throws InputError "SOURCE:LINE:COL: KEY: problem". Velocities are zero.
BodyState parse_body(std::string_view text, std::string_view source);
BodyState read_body_file(const std::filesystem::path& path);

}  // namespace animat

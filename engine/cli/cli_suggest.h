// The closest of a list of names to a misspelt one (edit distance), for "did you mean" hints.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace animat {

// The name within edit distance max(2, |word| / 3) of `word` (the first of the nearest), if any.
std::optional<std::string> closest_name(std::string_view word,
                                        const std::vector<std::string>& names);

}  // namespace animat

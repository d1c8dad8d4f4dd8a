#include "plugins/first_party.h"

#include <vector>

#include "plugins/plugin_registry.h"

namespace animat {

std::span<const FirstPartyPart> first_party_parts() {
  static const std::vector<FirstPartyPart> all = [] {
    std::vector<FirstPartyPart> v;
    for (const auto share : {&native_parts, &box2d_parts, &controller_parts, &task_parts})
      for (const FirstPartyPart& p : share()) v.push_back(p);
    return v;
  }();
  return all;
}

const Components& first_party_components() {
  static const PluginRegistry r;
  return r;
}

}  // namespace animat

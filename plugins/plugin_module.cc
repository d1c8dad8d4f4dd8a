// One first-party plugin library: it registers the descriptors of its share of the first-party
// table, named by ANIMAT_PLUGIN_PARTS (plugins/CMakeLists.txt builds one library per share).
#include "plugins/first_party.h"

namespace {

int add_parts(animat_registrar* r) {
  for (const animat::FirstPartyPart& p : animat::ANIMAT_PLUGIN_PARTS())
    if (const int rc = r->add(r, p.descriptor)) return rc;
  return 0;
}

}  // namespace

ANIMAT_PLUGIN_EXPORT_ENTRY(add_parts)

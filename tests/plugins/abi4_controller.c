/* A controller built for ABI 4, whose table is another shape: the loader must refuse it, asking
 * for a rebuild against this ABI, without reading its table. */
#include <stddef.h>

#include "plugins/animat_plugin.h"

static const animat_plugin_descriptor kOld = {
    4, "abi4", ANIMAT_PLUGIN_CONTROLLER, "built for ABI 4", NULL, NULL, NULL, NULL};

int animat_plugin_register(animat_registrar* r) {
  return r->add(r, &kOld);
}

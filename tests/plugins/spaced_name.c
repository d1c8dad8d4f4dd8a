/* A backend whose name holds a newline, which would forge a line of `animat plugins`: refused. */
#include <stddef.h>

#include "plugins/animat_plugin.h"

static const animat_backend_api kBackend = {0};
static const animat_plugin_descriptor kSpaced = {ANIMAT_PLUGIN_ABI_VERSION,
                                                 "a\nskipped b",
                                                 ANIMAT_PLUGIN_BACKEND,
                                                 "a forged line",
                                                 NULL,
                                                 &kBackend,
                                                 NULL,
                                                 NULL};

int animat_plugin_register(animat_registrar* r) {
  return r->add(r, &kSpaced);
}

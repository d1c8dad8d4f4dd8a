/* A backend whose table leaves required callbacks NULL: the loader refuses it when it
 * registers, before any call could reach NULL. */
#include <stddef.h>

#include "plugins/animat_plugin.h"

static void* configure(const animat_config* config) {
  (void)config;
  return NULL;
}

static const animat_backend_api kBackend = {.capabilities = ANIMAT_BACKEND_LANES,
                                            .configure = configure};
static const animat_plugin_descriptor kHoley = {ANIMAT_PLUGIN_ABI_VERSION,
                                                "holey",
                                                ANIMAT_PLUGIN_BACKEND,
                                                "NULL callbacks",
                                                NULL,
                                                &kBackend,
                                                NULL,
                                                NULL};

int animat_plugin_register(animat_registrar* r) {
  return r->add(r, &kHoley);
}

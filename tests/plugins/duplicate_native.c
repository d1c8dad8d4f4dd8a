/* A second backend named "native": the loader must keep the first and report this one. */
#include "plugins/animat_plugin.h"

static const animat_backend_api kApi = {0};
static const animat_plugin_descriptor kNative = {ANIMAT_PLUGIN_ABI_VERSION,
                                                 "native",
                                                 ANIMAT_PLUGIN_BACKEND,
                                                 "an impostor",
                                                 NULL,
                                                 &kApi,
                                                 NULL,
                                                 NULL};

int animat_plugin_register(animat_registrar* r) {
  return r->add(r, &kNative);
}

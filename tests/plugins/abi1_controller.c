/* A controller built for ABI 1, whose callback table ends before the ABI 2 callbacks: the loader
 * must take it and read those as absent. Every cell's output k is k / 4. */
#include <stdlib.h>

#include "plugins/animat_plugin.h"

typedef struct abi1_controller_api {
  void* (*create)(const animat_config* config, const animat_element* genome, int num_elements,
                  int max_cells);
  void (*destroy)(void* self);
  void* (*clone)(const void* self);
  void (*set_num_cells)(void* self, int n);
  void (*copy_cell)(void* self, int from, int to);
  void (*set_output)(void* self, int output, int cell, double value);
  void (*step)(void* self, int step, const double* inputs, const int32_t* springs, int num_springs);
  double (*output)(const void* self, int output, int cell);
} abi1_controller_api;

static void* create(const animat_config* c, const animat_element* g, int n, int max_cells) {
  (void)c;
  (void)g;
  (void)n;
  (void)max_cells;
  return malloc(1);
}
static void destroy(void* self) { free(self); }
static void* clone(const void* self) {
  (void)self;
  return malloc(1);
}
static void set_num_cells(void* self, int n) {
  (void)self;
  (void)n;
}
static void copy_cell(void* self, int from, int to) {
  (void)self;
  (void)from;
  (void)to;
}
static void set_output(void* self, int output, int cell, double value) {
  (void)self;
  (void)output;
  (void)cell;
  (void)value;
}
static void step(void* self, int s, const double* inputs, const int32_t* springs, int n) {
  (void)self;
  (void)s;
  (void)inputs;
  (void)springs;
  (void)n;
}
static double output(const void* self, int output, int cell) {
  (void)self;
  (void)cell;
  return 0.25 * output;
}

static const abi1_controller_api kApi = {create,    destroy,    clone, set_num_cells,
                                         copy_cell, set_output, step,  output};
/* It claims the waveform's keys, lists among them, which ABI 1 cannot carry. */
static const char* const kKeys[] = {"scene.waveform.*", NULL};
static const animat_plugin_descriptor kOld = {
    1, "abi1", ANIMAT_PLUGIN_CONTROLLER, "built for ABI 1", kKeys, NULL,
    (const animat_controller_api*)&kApi, NULL};

int animat_plugin_register(animat_registrar* r) { return r->add(r, &kOld); }

/* The animat plugin ABI, version 4: everything a plugin library needs, and nothing else.
 *
 * A plugin is a shared library (CMake MODULE) exporting one C function,
 *
 *     int animat_plugin_register(animat_registrar* r);
 *
 * which calls r->add(r, &descriptor) once per plugin it provides and returns 0 (non-zero: it
 * failed). The loader finds libraries in the plugin directories (next to the executable, then
 * ANIMAT_PLUGIN_PATH, then the experiment's plugin_dirs), dlopens the regular files among them in
 * sorted order and reports any file that fails (not a regular file, not a shared object, no
 * entry point, wrong ABI version, duplicate name, a registration that returns non-zero) without
 * stopping: the file is skipped.
 *
 * Failure values: a callback that can fail says so by returning the failure value its comment
 * gives (NULL or NaN), after report (animat_config) where it has a config to report to. The host
 * then stops the command with one line naming the plugin and why, exit code 2. A callback
 * without a failure value must not fail. No callback, nor the entry point, may let a C++
 * exception out (plugins/plugin_export.h catches them for C++ plugins).
 *
 * Three kinds of plugin, each a plain C table of callbacks:
 *   - backend: the physics of a body (cells as point masses, springs, outline, chambers);
 *   - controller: what drives each cell (the GRN, a prescribed waveform);
 *   - task: which evaluation tests run and how their results become a fitness.
 * Units are the model's: lengths in u, time in steps, mass in cell masses. All arrays are
 * structure-of-arrays doubles; the host owns every pointer it passes, for the call only.
 * The header is C so that a plugin may be built by any compiler against it alone.
 */
#ifndef ANIMAT_PLUGIN_H_
#define ANIMAT_PLUGIN_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ANIMAT_PLUGIN_ABI_VERSION 4
/* Callbacks marked "ABI 2", "ABI 3" or "ABI 4" are appended to their tables and may be NULL.
 * The others may not: a table with one of them NULL, or with part of an all-or-none group, is
 * refused when it registers (the file is skipped and reported). The loader takes plugins of ABI 1
 * to 3 too: their tables end before the later callbacks, which then read as NULL. A plugin of ABI 1
 * or 2 reads numbers only; a list or text key among its config_keys that the experiment sets is
 * refused with the key's place in the file. */

typedef enum animat_plugin_kind {
  ANIMAT_PLUGIN_BACKEND = 1,
  ANIMAT_PLUGIN_CONTROLLER = 2,
  ANIMAT_PLUGIN_TASK = 3
} animat_plugin_kind;

/* The experiment's settings as the plugin sees them, every key by its dotted path (e.g.
 * "physics.spring_k", "scene.waveform.phase"). The config, and every pointer it returns, stays
 * valid for the call it is passed to, or, given to configure, until the release of what
 * configure made (whose callbacks may report through it). */
typedef struct animat_config {
  const void* host;
  /* 1 and the value of a number, whole number, boolean (0 or 1) or enumeration (its index);
   * 0 if the key is none of these. */
  int (*get_number)(const struct animat_config* c, const char* key, double* value);
  /* ABI 3. The number of elements of a list key, -1 if the key is not a list. */
  int (*get_size)(const struct animat_config* c, const char* key);
  /* ABI 3. 1 and element i of a list of numbers, 0 if there is none. */
  int (*get_number_at)(const struct animat_config* c, const char* key, int i, double* value);
  /* ABI 3. A text: with i = -1 the value of a text key (an enumeration as its name), with
   * i >= 0 element i of a list of texts; NULL if there is none. */
  const char* (*get_text)(const struct animat_config* c, const char* key, int i);
  /* ABI 3. Key i of all the host's keys (0, 1, ... until NULL): a plugin may refuse a key it
   * does not know instead of ignoring it. */
  const char* (*key_at)(const struct animat_config* c, int i);
  /* ABI 3. Why the call in progress fails (a create, configure, create_configured or fitness
   * about to return its failure value), with the key at fault or NULL: the host reports it, with
   * the key's place in the file. */
  void (*report)(const struct animat_config* c, const char* key, const char* message);
} animat_config;

/* A body's topology, frozen between set_scene calls. */
typedef struct animat_scene {
  int num_cells;
  int num_springs;
  const int32_t* springs; /* 2 per spring: the cells it joins */
  const double* rest0;    /* u, rest length at maturation (or 2 r in development) */
  int num_outline;
  const int32_t* outline; /* spring indices on the outer face: fluid drag acts here */
  int num_chambers;
  const int32_t* chamber_start; /* CSR, num_chambers + 1 entries */
  const int32_t* chamber_cells; /* counter-clockwise */
  const int32_t* chamber_edges; /* spring from each chamber cell to the next */
  const double* chamber_area0;  /* u^2 */
  int development;              /* 1: developmental drag on, chambers off */
} animat_scene;

/* Positions (u) and velocities (u/step) of num_cells cells. */
typedef struct animat_state {
  int num_cells;
  double* x;
  double* y;
  double* vx;
  double* vy;
} animat_state;

typedef struct animat_backend_api {
  void* (*create)(const animat_config* config); /* NULL on failure */
  void (*destroy)(void* self);
  void (*set_scene)(void* self, const animat_scene* scene, const animat_state* state);
  void (*set_rest_lengths)(void* self, const double* rest, int num_springs);
  void (*step)(void* self);              /* one simulation step (the backend's sub-steps) */
  void (*substep)(void* self, double h); /* one integration sub-step of h steps */
  void (*get_state)(const void* self, animat_state* out); /* out has num_cells filled in */
  void (*set_state)(void* self, const animat_state* state);
  /* ABI 2, optional: the cells' actuation e - c (num_cells values), from which the backend
   * derives the rest lengths (docs/model.md, actuation). NULL: the host sends
   * set_rest_lengths. */
  void (*set_actuation)(void* self, const double* act, int num_cells);
  /* ABI 3, optional (all three or none): read the config once per run into a configuration
   * (NULL on failure, after report), create any number of backends from it (from several
   * threads at once; NULL on failure, after report), and release it after the last. */
  void* (*configure)(const animat_config* config);
  void (*release)(void* configured);
  void* (*create_configured)(const void* configured);
  /* ABI 4, optional (all or none): bodies of the current adult scene stepped together as the
   * lanes of a batch (docs/batching.md). batches: whether create_batch gives one now (non-zero);
   * create_batch: `lanes` bodies at the backend's state, NULL on failure (an error, not a
   * fallback: batches said it would give one). Each lane's result must not depend on the number
   * of lanes or on the other lanes. batch_step steps every lane not retired. */
  int (*batches)(const void* self);
  void* (*create_batch)(const void* self, int lanes);
  void (*destroy_batch)(void* batch);
  void (*batch_set_state)(void* batch, int lane, const animat_state* state);
  void (*batch_set_rest_lengths)(void* batch, int lane, const double* rest, int num_springs);
  void (*batch_set_actuation)(void* batch, int lane, const double* act, int num_cells);
  void (*batch_step)(void* batch);
  void (*batch_get_state)(const void* batch, int lane, animat_state* out);
  void (*batch_retire)(void* batch, int lane);
} animat_backend_api;

/* Inputs per cell (column-major, ANIMAT_NUM_INPUTS x max_cells; the first num_cells columns
 * are the cells'): morphogens 0-2, bias, food.
 * Outputs per cell: division, rotate_left, rotate_right, contraction, expansion. */
#define ANIMAT_NUM_INPUTS 5
#define ANIMAT_NUM_OUTPUTS 5

/* One genome element: type 'P', 'T', 'D', 'I' or 'O'; role as in genome files. */
typedef struct animat_element {
  char type;
  int8_t sign;
  uint8_t role;
  double x, y;
} animat_element;

typedef struct animat_controller_api {
  /* genome may be NULL for controllers that do not read one (a prescribed waveform). NULL on
   * failure, after report. */
  void* (*create)(const animat_config* config, const animat_element* genome, int num_elements,
                  int max_cells);
  void (*destroy)(void* self);
  void* (*clone)(const void* self); /* NULL on failure */
  void (*set_num_cells)(void* self, int n);
  void (*copy_cell)(void* self, int from, int to);
  void (*set_output)(void* self, int output, int cell, double value);
  void (*step)(void* self, int step, const double* inputs, const int32_t* springs, int num_springs);
  double (*output)(const void* self, int output, int cell);
  /* ABI 2, optional: output(output, i) of cells 0 .. num_cells - 1 into out. */
  void (*outputs)(const void* self, int output, double* out, int num_cells);
  /* ABI 2, optional: the inputs whose bit (1 << input) is set are 0 in every cell from the next
   * step until the next call, so the controller may leave them out of its work. */
  void (*set_silent_inputs)(void* self, uint32_t mask);
  /* ABI 3, optional (all three or none): as for backends, the config read once per run; configure
   * and create_configured return NULL on failure, after report. */
  void* (*configure)(const animat_config* config);
  void (*release)(void* configured);
  void* (*create_configured)(const void* configured, const animat_element* genome, int num_elements,
                             int max_cells);
} animat_controller_api;

/* What the evaluation measured: test 1 and the food tests the task asked for. */
typedef struct animat_test_results {
  double displacement; /* u, test 1 */
  int num_food_tests;
  const double* remaining; /* u, d_n */
  const int32_t* steps;    /* t_n */
} animat_test_results;

typedef struct animat_task_api {
  int food_tests; /* food tests to run after test 1 (0 .. 4) */
  /* NaN on failure, after report. */
  double (*fitness)(const animat_config* config, const animat_test_results* results);
  /* ABI 3, optional (all three or none): the config read once per run (configure: NULL on
   * failure, after report); fitness_configured is then called instead of fitness, from several
   * threads at once (NaN on failure, after report). */
  void* (*configure)(const animat_config* config);
  void (*release)(void* configured);
  double (*fitness_configured)(const void* configured, const animat_test_results* results);
} animat_task_api;

typedef struct animat_plugin_descriptor {
  uint32_t abi_version; /* ANIMAT_PLUGIN_ABI_VERSION */
  const char* name;     /* unique per kind, e.g. "native", "grn", "chemotaxis" */
  animat_plugin_kind kind;
  const char* description;        /* one line */
  const char* const* config_keys; /* the keys it reads, NULL-terminated */
  const animat_backend_api* backend;
  const animat_controller_api* controller;
  const animat_task_api* task;
} animat_plugin_descriptor;

typedef struct animat_registrar {
  void* host;
  /* Returns 0, or non-zero if the descriptor is refused (the loader reports why and skips the
   * whole file). The host copies the descriptor, its strings, its key list and its callback
   * table before it returns: none of them needs to outlive the call (they may live on the
   * registration function's stack). The callbacks themselves must stay loaded: the host never
   * dlcloses a plugin. */
  int (*add)(struct animat_registrar* r, const animat_plugin_descriptor* d);
} animat_registrar;

typedef int (*animat_plugin_register_fn)(animat_registrar* r);
#define ANIMAT_PLUGIN_ENTRY "animat_plugin_register"

#ifdef __cplusplus
}
#endif

#endif /* ANIMAT_PLUGIN_H_ */

/* The animat plugin ABI, version 5: everything a plugin library needs, and nothing else.
 *
 * A plugin is a shared library (CMake MODULE) exporting one C function,
 *
 *     int animat_plugin_register(animat_registrar* r);
 *
 * which calls r->add(r, &descriptor) once per plugin it provides and returns 0 (non-zero: it
 * failed). The loader finds libraries in the plugin directories (next to the executable, then
 * ANIMAT_PLUGIN_PATH, then the experiment's plugin_dirs), dlopens the regular files among them in
 * sorted order and reports any file that fails (not a regular file, not a shared object, no
 * entry point, another ABI version, a name already taken, a NULL callback, a registration that
 * returns non-zero) without stopping: the file is skipped. The first-party parts (backends
 * "native" and "box2d", controllers "grn" and "waveform", tasks "chemotaxis" and "locomotion")
 * are built into the program; plugins add others.
 *
 * Every callback has a failure value: 0 is success for those returning int, and non-zero, NULL
 * or NaN (as its comment gives) is failure, after report (animat_config) where the plugin has a
 * config to report to. The host then stops the command with one line naming the plugin and why,
 * exit code 2. Only destroy and release, which free, have none. No callback, nor the entry
 * point, may let a C++ exception out (plugins/plugin_export.h catches them for C++ plugins).
 * Every callback of a table is required (none may be NULL), except those a capability bit the
 * table leaves out makes unused.
 *
 * Three kinds of plugin, each a plain C table of callbacks:
 *   - backend: the physics of a world of bodies of one scene (cells as point masses, springs,
 *     outline, chambers);
 *   - controller: what drives each cell (the GRN, a prescribed waveform);
 *   - task: which evaluation tests run and how their results become a fitness.
 * Each kind reads the experiment once per run (configure) and makes any number of objects from
 * what it read (create), from several threads at once.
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

#define ANIMAT_PLUGIN_ABI_VERSION 5

typedef enum animat_plugin_kind {
  ANIMAT_PLUGIN_BACKEND = 1,
  ANIMAT_PLUGIN_CONTROLLER = 2,
  ANIMAT_PLUGIN_TASK = 3
} animat_plugin_kind;

/* The experiment's settings as the plugin sees them, every key by its dotted path (e.g.
 * "physics.spring_k", "scene.waveform.phase"). A plugin reads only the keys its descriptor
 * declares (config_keys): reading another fails the run, naming the key. The config given to
 * configure, and every pointer it returns, stays valid until the release of what configure made
 * (whose callbacks may report through it). */
typedef struct animat_config {
  const void* host;
  /* 1 and the value of a number, whole number, boolean (0 or 1) or enumeration (its index);
   * 0 if the key is none of these. */
  int (*get_number)(const struct animat_config* c, const char* key, double* value);
  /* The number of elements of a list key, -1 if the key is not a list. */
  int (*get_size)(const struct animat_config* c, const char* key);
  /* 1 and element i of a list of numbers, 0 if there is none. */
  int (*get_number_at)(const struct animat_config* c, const char* key, int i, double* value);
  /* A text: with i = -1 the value of a text key (an enumeration as its name), with
   * i >= 0 element i of a list of texts; NULL if there is none. */
  const char* (*get_text)(const struct animat_config* c, const char* key, int i);
  /* Key i of the keys the plugin declares that the host has (0, 1, ... until NULL). */
  const char* (*key_at)(const struct animat_config* c, int i);
  /* Why the call in progress fails (a callback about to return its failure value), with the key
   * at fault or NULL: the host reports it, with the key's place in the file. */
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

/* Backend capabilities. */
/* Takes set_actuation: the cells' actuation e - c, from which the backend derives the rest
 * lengths (docs/model.md, actuation). Without it set_actuation may be NULL, and the host sends
 * set_rest_lengths instead. */
#define ANIMAT_BACKEND_ACTUATION 1u
/* A world holds any number of lanes. Without it set_scene is only ever given one lane, and the
 * host makes one world per lane. */
#define ANIMAT_BACKEND_LANES 2u

/* A world of `lanes` bodies of one scene, stepped together: one lane in development, test 1 and
 * replays, the food tests of an individual as lanes of one world. A lane's result must not
 * depend on the number of lanes or on the other lanes. */
typedef struct animat_backend_api {
  uint32_t capabilities;                           /* ANIMAT_BACKEND_* */
  void* (*configure)(const animat_config* config); /* NULL on failure */
  void (*release)(void* configured);
  void* (*create)(const void* configured); /* an empty world; NULL on failure */
  void (*destroy)(void* world);
  /* A new scene (a topology change) for `lanes` bodies, each at `state`, none retired. */
  int (*set_scene)(void* world, const animat_scene* scene, const animat_state* state, int lanes);
  int (*set_rest_lengths)(void* world, int lane, const double* rest, int num_springs);
  int (*set_actuation)(void* world, int lane, const double* act, int num_cells);
  /* The lane is done: it is not stepped again and its state stays as it is. */
  int (*retire)(void* world, int lane);
  int (*step)(void* world);              /* one simulation step of every live lane */
  int (*substep)(void* world, double h); /* one integration sub-step of h steps */
  /* out has num_cells filled in */
  int (*get_state)(const void* world, int lane, animat_state* out);
  int (*set_state)(void* world, int lane, const animat_state* state);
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
  void* (*configure)(const animat_config* config); /* NULL on failure */
  void (*release)(void* configured);
  /* genome may be NULL for controllers that do not read one (a prescribed waveform). NULL on
   * failure. */
  void* (*create)(const void* configured, const animat_element* genome, int num_elements,
                  int max_cells);
  void (*destroy)(void* self);
  void* (*clone)(const void* self); /* NULL on failure */
  int (*set_num_cells)(void* self, int n);
  int (*copy_cell)(void* self, int from, int to);
  int (*set_output)(void* self, int output, int cell, double value);
  int (*step)(void* self, int step, const double* inputs, const int32_t* springs, int num_springs);
  double (*output)(const void* self, int output, int cell); /* NaN on failure */
  /* output(output, i) of cells 0 .. num_cells - 1 into out. */
  int (*outputs)(const void* self, int output, double* out, int num_cells);
  /* The inputs whose bit (1 << input) is set are 0 in every cell from the next step until the
   * next call, so the controller may leave them out of its work (or ignore the mask). */
  int (*set_silent_inputs)(void* self, uint32_t mask);
} animat_controller_api;

/* What the evaluation measured: test 1 and the food tests the task asked for. */
typedef struct animat_test_results {
  double displacement; /* u, test 1 */
  int num_food_tests;
  const double* remaining; /* u, d_n */
  const int32_t* steps;    /* t_n */
} animat_test_results;

typedef struct animat_task_api {
  int food_tests;                                  /* food tests to run after test 1 (0 .. 4) */
  void* (*configure)(const animat_config* config); /* NULL on failure */
  void (*release)(void* configured);
  /* From several threads at once. NaN on failure. */
  double (*fitness)(const void* configured, const animat_test_results* results);
} animat_task_api;

/* Every callback of each table, in order: the host checks a table by this list. */
/* clang-format off */
#define ANIMAT_BACKEND_CALLBACKS(X)                                                      \
  X(configure) X(release) X(create) X(destroy) X(set_scene) X(set_rest_lengths)          \
  X(set_actuation) X(retire) X(step) X(substep) X(get_state) X(set_state)
#define ANIMAT_CONTROLLER_CALLBACKS(X)                                                   \
  X(configure) X(release) X(create) X(destroy) X(clone) X(set_num_cells) X(copy_cell)    \
  X(set_output) X(step) X(output) X(outputs) X(set_silent_inputs)
/* clang-format on */
#define ANIMAT_TASK_CALLBACKS(X) X(configure) X(release) X(fitness)

typedef struct animat_plugin_descriptor {
  uint32_t abi_version; /* ANIMAT_PLUGIN_ABI_VERSION */
  const char* name;     /* unique per kind, e.g. "native", "grn", "chemotaxis" */
  animat_plugin_kind kind;
  const char* description; /* one line */
  /* The keys it reads, NULL-terminated; a pattern ending in '*' takes every key it begins. */
  const char* const* config_keys;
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

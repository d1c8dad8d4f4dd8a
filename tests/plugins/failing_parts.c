/* A backend, a controller and a task named "failing" whose one callback named by the environment
 * variable ANIMAT_TEST_FAIL returns its documented failure value (animat_plugin.h), to show the
 * host handles each: "register", "backend.configure", "backend.create", "backend.step",
 * "controller.configure", "controller.create", "controller.clone", "controller.step",
 * "task.configure", "task.fitness"; and "undeclared" reads a key it does not declare. Unset, every
 * callback works: the backend holds the cells still (a world of any number of lanes), the
 * controller pulses every cell, the fitness is the displacement. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plugins/animat_plugin.h"

#define MAX_CELLS 64 /* above the schema's largest development.max_cells */

static int failing(const char* callback) {
  const char* which = getenv("ANIMAT_TEST_FAIL");
  return which && strcmp(which, callback) == 0;
}

static void report(const animat_config* c, const char* callback) {
  if (c && c->report) c->report(c, NULL, callback);
}

/* What configure makes: the config, to report through until release. */
typedef struct {
  const animat_config* config;
} configured_t;

static void* configure_as(const animat_config* c, const char* callback) {
  configured_t* cf;
  double ignored;
  /* "undeclared": a key its (empty) config_keys do not declare is read. */
  if (failing("undeclared")) c->get_number(c, "physics.spring_k", &ignored);
  if (failing(callback)) {
    report(c, "configure failing on purpose");
    return NULL;
  }
  cf = malloc(sizeof *cf);
  if (cf) cf->config = c;
  return cf;
}
static void release(void* configured) {
  free(configured);
}

/* --- the backend: cells that stay where they are put ---------------------------------------- */

typedef struct {
  int n;
  double x[MAX_CELLS], y[MAX_CELLS], vx[MAX_CELLS], vy[MAX_CELLS];
} body_t;

static void put(body_t* b, const animat_state* s) {
  b->n = s->num_cells < MAX_CELLS ? s->num_cells : MAX_CELLS;
  memcpy(b->x, s->x, (size_t)b->n * sizeof(double));
  memcpy(b->y, s->y, (size_t)b->n * sizeof(double));
  memcpy(b->vx, s->vx, (size_t)b->n * sizeof(double));
  memcpy(b->vy, s->vy, (size_t)b->n * sizeof(double));
}
static void take(const body_t* b, animat_state* out) {
  const int n = out->num_cells < b->n ? out->num_cells : b->n;
  memcpy(out->x, b->x, (size_t)n * sizeof(double));
  memcpy(out->y, b->y, (size_t)n * sizeof(double));
  memcpy(out->vx, b->vx, (size_t)n * sizeof(double));
  memcpy(out->vy, b->vy, (size_t)n * sizeof(double));
}

typedef struct {
  const animat_config* config;
  int lanes;
  body_t* body;
} world_t;

static void* backend_configure(const animat_config* c) {
  return configure_as(c, "backend.configure");
}
static void* backend_create(const void* configured) {
  world_t* w;
  if (failing("backend.create")) {
    report(((const configured_t*)configured)->config, "create failing on purpose");
    return NULL;
  }
  w = calloc(1, sizeof *w);
  if (w) w->config = ((const configured_t*)configured)->config;
  return w;
}
static void backend_destroy(void* self) {
  free(((world_t*)self)->body);
  free(self);
}
static int set_scene(void* self, const animat_scene* scene, const animat_state* state, int lanes) {
  world_t* w = self;
  int i;
  (void)scene;
  free(w->body);
  w->body = malloc((size_t)lanes * sizeof(body_t));
  if (!w->body) return 1;
  w->lanes = lanes;
  for (i = 0; i < lanes; ++i) put(&w->body[i], state);
  return 0;
}
static int set_rest_lengths(void* self, int lane, const double* rest, int num_springs) {
  (void)self;
  (void)lane;
  (void)rest;
  (void)num_springs;
  return 0;
}
static int retire(void* self, int lane) {
  (void)self;
  (void)lane;
  return 0;
}
static int backend_step(void* self) {
  if (failing("backend.step")) {
    report(((world_t*)self)->config, "step failing on purpose");
    return 1;
  }
  return 0;
}
static int substep(void* self, double h) {
  (void)h;
  return backend_step(self);
}
static int get_state(const void* self, int lane, animat_state* out) {
  take(&((const world_t*)self)->body[lane], out);
  return 0;
}
static int set_state(void* self, int lane, const animat_state* state) {
  put(&((world_t*)self)->body[lane], state);
  return 0;
}

static const animat_backend_api backend_api = {ANIMAT_BACKEND_LANES,
                                               backend_configure,
                                               release,
                                               backend_create,
                                               backend_destroy,
                                               set_scene,
                                               set_rest_lengths,
                                               NULL,
                                               retire,
                                               backend_step,
                                               substep,
                                               get_state,
                                               set_state};

/* --- the controller: every cell contracts and expands in turn, none divides ------------------ */

typedef struct {
  int step;
} controller_t;

static void* controller_configure(const animat_config* c) {
  return configure_as(c, "controller.configure");
}
static void* controller_create(const void* configured, const animat_element* genome, int n,
                               int max_cells) {
  (void)genome;
  (void)n;
  (void)max_cells;
  if (failing("controller.create")) {
    report(((const configured_t*)configured)->config, "create failing on purpose");
    return NULL;
  }
  return calloc(1, sizeof(controller_t));
}
static void controller_destroy(void* self) {
  free(self);
}
static void* clone(const void* self) {
  controller_t* copy;
  if (failing("controller.clone")) return NULL;
  copy = malloc(sizeof *copy);
  if (copy) *copy = *(const controller_t*)self;
  return copy;
}
static int set_num_cells(void* self, int n) {
  (void)self;
  (void)n;
  return 0;
}
static int copy_cell(void* self, int from, int to) {
  (void)self;
  (void)from;
  (void)to;
  return 0;
}
static int set_output(void* self, int output, int cell, double value) {
  (void)self;
  (void)output;
  (void)cell;
  (void)value;
  return 0;
}
static int controller_step(void* self, int step, const double* inputs, const int32_t* springs,
                           int num_springs) {
  (void)inputs;
  (void)springs;
  (void)num_springs;
  if (failing("controller.step")) return 1;
  ((controller_t*)self)->step = step;
  return 0;
}
static double output(const void* self, int output, int cell) {
  const double phase = 0.1 * ((const controller_t*)self)->step;
  (void)cell;
  if (output == 3) return 0.5 + 0.5 * sin(phase); /* contraction */
  if (output == 4) return 0.5 - 0.5 * sin(phase); /* expansion */
  return 0.0;
}
static int outputs(const void* self, int which, double* out, int num_cells) {
  int i;
  for (i = 0; i < num_cells; ++i) out[i] = output(self, which, i);
  return 0;
}
static int set_silent_inputs(void* self, uint32_t mask) {
  (void)self;
  (void)mask;
  return 0;
}

static const animat_controller_api controller_api = {controller_configure,
                                                     release,
                                                     controller_create,
                                                     controller_destroy,
                                                     clone,
                                                     set_num_cells,
                                                     copy_cell,
                                                     set_output,
                                                     controller_step,
                                                     output,
                                                     outputs,
                                                     set_silent_inputs};

/* --- the task: test 1 only, the displacement ------------------------------------------------ */

static void* task_configure(const animat_config* c) {
  return configure_as(c, "task.configure");
}
static double fitness(const void* configured, const animat_test_results* r) {
  if (failing("task.fitness")) {
    report(((const configured_t*)configured)->config, "fitness failing on purpose");
    return NAN;
  }
  return r->displacement;
}

static const animat_task_api task_api = {0, task_configure, release, fitness};

static const animat_plugin_descriptor kBackend = {ANIMAT_PLUGIN_ABI_VERSION,
                                                  "failing",
                                                  ANIMAT_PLUGIN_BACKEND,
                                                  "fails on request",
                                                  NULL,
                                                  &backend_api,
                                                  NULL,
                                                  NULL};
static const animat_plugin_descriptor kController = {
    ANIMAT_PLUGIN_ABI_VERSION, "failing", ANIMAT_PLUGIN_CONTROLLER, "fails on request", NULL, NULL,
    &controller_api,           NULL};
static const animat_plugin_descriptor kTask = {ANIMAT_PLUGIN_ABI_VERSION,
                                               "failing",
                                               ANIMAT_PLUGIN_TASK,
                                               "fails on request",
                                               NULL,
                                               NULL,
                                               NULL,
                                               &task_api};

int animat_plugin_register(animat_registrar* r) {
  if (failing("register")) return 1;
  if (r->add(r, &kBackend) || r->add(r, &kController) || r->add(r, &kTask)) return 1;
  return 0;
}

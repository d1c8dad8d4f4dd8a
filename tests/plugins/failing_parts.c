/* A backend, a controller and a task named "failing" whose one callback named by the environment
 * variable ANIMAT_TEST_FAIL returns its documented failure value (animat_plugin.h), to show the
 * host handles each: "register", "backend.create", "backend.configure",
 * "backend.create_configured", "backend.create_batch", "controller.create",
 * "controller.configure", "controller.create_configured", "controller.clone", "task.fitness",
 * "task.configure", "task.fitness_configured". Unset, every callback works: the backend holds
 * the cells still, the controller pulses every cell, the fitness is the displacement. Failing
 * "backend.create", "controller.create" or "task.fitness" leaves out the kind's configure, so
 * that the host calls that callback. */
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
  body_t body;
  int development;
} backend_t;

static void* backend_new(void) {
  return calloc(1, sizeof(backend_t));
}
static void* backend_create(const animat_config* c) {
  if (failing("backend.create")) {
    report(c, "create failing on purpose");
    return NULL;
  }
  return backend_new();
}
static void* backend_configure(const animat_config* c) {
  return configure_as(c, "backend.configure");
}
static void* backend_create_configured(const void* configured) {
  if (failing("backend.create_configured")) {
    report(((const configured_t*)configured)->config, "create_configured failing on purpose");
    return NULL;
  }
  return backend_new();
}
static void backend_destroy(void* self) {
  free(self);
}
static void set_scene(void* self, const animat_scene* scene, const animat_state* state) {
  ((backend_t*)self)->development = scene->development;
  put(&((backend_t*)self)->body, state);
}
static void set_rest_lengths(void* self, const double* rest, int num_springs) {
  (void)self;
  (void)rest;
  (void)num_springs;
}
static void backend_step(void* self) {
  (void)self;
}
static void substep(void* self, double h) {
  (void)self;
  (void)h;
}
static void get_state(const void* self, animat_state* out) {
  take(&((const backend_t*)self)->body, out);
}
static void set_state(void* self, const animat_state* state) {
  put(&((backend_t*)self)->body, state);
}

typedef struct {
  int lanes;
  body_t* body;
} batch_t;

static int batches(const void* self) {
  return !((const backend_t*)self)->development;
}
static void* create_batch(const void* self, int lanes) {
  batch_t* b;
  int i;
  if (failing("backend.create_batch") || lanes < 1) return NULL;
  b = malloc(sizeof *b);
  if (!b) return NULL;
  b->lanes = lanes;
  b->body = malloc((size_t)lanes * sizeof(body_t));
  if (!b->body) {
    free(b);
    return NULL;
  }
  for (i = 0; i < lanes; ++i) b->body[i] = ((const backend_t*)self)->body;
  return b;
}
static void destroy_batch(void* batch) {
  free(((batch_t*)batch)->body);
  free(batch);
}
static void batch_set_state(void* batch, int lane, const animat_state* state) {
  put(&((batch_t*)batch)->body[lane], state);
}
static void batch_set_rest_lengths(void* batch, int lane, const double* rest, int num_springs) {
  (void)batch;
  (void)lane;
  (void)rest;
  (void)num_springs;
}
static void batch_set_actuation(void* batch, int lane, const double* act, int num_cells) {
  (void)batch;
  (void)lane;
  (void)act;
  (void)num_cells;
}
static void batch_step(void* batch) {
  (void)batch;
}
static void batch_get_state(const void* batch, int lane, animat_state* out) {
  take(&((const batch_t*)batch)->body[lane], out);
}
static void batch_retire(void* batch, int lane) {
  (void)batch;
  (void)lane;
}

static animat_backend_api backend_api = {backend_create,
                                         backend_destroy,
                                         set_scene,
                                         set_rest_lengths,
                                         backend_step,
                                         substep,
                                         get_state,
                                         set_state,
                                         NULL,
                                         backend_configure,
                                         release,
                                         backend_create_configured,
                                         batches,
                                         create_batch,
                                         destroy_batch,
                                         batch_set_state,
                                         batch_set_rest_lengths,
                                         batch_set_actuation,
                                         batch_step,
                                         batch_get_state,
                                         batch_retire};

/* --- the controller: every cell contracts and expands in turn, none divides ------------------ */

typedef struct {
  int step;
} controller_t;

static void* controller_new(void) {
  return calloc(1, sizeof(controller_t));
}
static void* controller_create(const animat_config* c, const animat_element* genome, int n,
                               int max_cells) {
  (void)genome;
  (void)n;
  (void)max_cells;
  if (failing("controller.create")) {
    report(c, "create failing on purpose");
    return NULL;
  }
  return controller_new();
}
static void* controller_configure(const animat_config* c) {
  return configure_as(c, "controller.configure");
}
static void* controller_create_configured(const void* configured, const animat_element* genome,
                                          int n, int max_cells) {
  (void)genome;
  (void)n;
  (void)max_cells;
  if (failing("controller.create_configured")) {
    report(((const configured_t*)configured)->config, "create_configured failing on purpose");
    return NULL;
  }
  return controller_new();
}
static void controller_destroy(void* self) {
  free(self);
}
static void* clone(const void* self) {
  controller_t* copy;
  if (failing("controller.clone")) return NULL;
  copy = controller_new();
  if (copy) *copy = *(const controller_t*)self;
  return copy;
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
static void controller_step(void* self, int step, const double* inputs, const int32_t* springs,
                            int num_springs) {
  (void)inputs;
  (void)springs;
  (void)num_springs;
  ((controller_t*)self)->step = step;
}
static double output(const void* self, int output, int cell) {
  const double phase = 0.1 * ((const controller_t*)self)->step;
  (void)cell;
  if (output == 3) return 0.5 + 0.5 * sin(phase); /* contraction */
  if (output == 4) return 0.5 - 0.5 * sin(phase); /* expansion */
  return 0.0;
}

static animat_controller_api controller_api = {controller_create,
                                               controller_destroy,
                                               clone,
                                               set_num_cells,
                                               copy_cell,
                                               set_output,
                                               controller_step,
                                               output,
                                               NULL,
                                               NULL,
                                               controller_configure,
                                               release,
                                               controller_create_configured};

/* --- the task: test 1 only, the displacement ------------------------------------------------ */

static double fitness(const animat_config* c, const animat_test_results* r) {
  if (failing("task.fitness")) {
    report(c, "fitness failing on purpose");
    return NAN;
  }
  return r->displacement;
}
static void* task_configure(const animat_config* c) {
  return configure_as(c, "task.configure");
}
static double fitness_configured(const void* configured, const animat_test_results* r) {
  if (failing("task.fitness_configured")) {
    report(((const configured_t*)configured)->config, "fitness_configured failing on purpose");
    return NAN;
  }
  return r->displacement;
}

static animat_task_api task_api = {0, fitness, task_configure, release, fitness_configured};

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
  if (failing("backend.create"))
    backend_api.configure = NULL, backend_api.release = NULL, backend_api.create_configured = NULL;
  if (failing("controller.create"))
    controller_api.configure = NULL, controller_api.release = NULL,
    controller_api.create_configured = NULL;
  if (failing("task.fitness"))
    task_api.configure = NULL, task_api.release = NULL, task_api.fitness_configured = NULL;
  if (r->add(r, &kBackend) || r->add(r, &kController) || r->add(r, &kTask)) return 1;
  return 0;
}

#include "plugins/plugin_registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "engine/force_laws.h"
#include "genome/input_error.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

static_assert(sizeof(Edge) == 2 * sizeof(int32_t), "springs cross the ABI as int32 pairs");

constexpr std::uint32_t kOldestAbi = 1;

// A plugin's callback table as this program reads it: an ABI 1 table ends before the ABI 2
// callbacks, which then read as NULL.
template <typename Api>
Api table(const Api* from, std::uint32_t abi, std::size_t abi1_size) {
  Api api{};
  std::memcpy(&api, from, abi >= 2 ? sizeof(Api) : abi1_size);
  return api;
}

// A backend behind the C table. The state is copied back after every call that changes it,
// so state() costs nothing.
class PluginBackend final : public PhysicsBackend {
 public:
  PluginBackend(std::string name, const animat_backend_api& api, void* self, double actuation_max)
      : name_(std::move(name)), api_(api), self_(self), actuation_max_(actuation_max) {}
  ~PluginBackend() override { api_.destroy(self_); }

  std::string_view name() const override { return name_; }

  void set_scene(const BodyScene& s, const BodyState& state) override {
    animat_scene c{};
    c.num_cells = s.num_cells;
    c.num_springs = s.num_springs();
    c.springs = reinterpret_cast<const int32_t*>(s.springs.data());
    c.rest0 = s.rest0.data();
    c.num_outline = static_cast<int>(s.outline.size());
    c.outline = s.outline.data();
    c.num_chambers = s.num_chambers();
    c.chamber_start = s.chamber_start.data();
    c.chamber_cells = s.chamber_cells.data();
    c.chamber_edges = s.chamber_edges.data();
    c.chamber_area0 = s.chamber_area0.data();
    c.development = s.development ? 1 : 0;
    springs_ = s.springs;
    rest0_ = s.rest0;
    actuated_.resize(rest0_.size());
    state_ = state;
    animat_state st = view(state_);
    api_.set_scene(self_, &c, &st);
    refresh();
  }
  void set_rest_lengths(std::span<const double> rest) override {
    api_.set_rest_lengths(self_, rest.data(), static_cast<int>(rest.size()));
  }
  // A table without set_actuation (ABI 1, or NULL) takes rest lengths computed here.
  void set_actuation(std::span<const double> act) override {
    if (api_.set_actuation) {
      api_.set_actuation(self_, act.data(), static_cast<int>(act.size()));
      return;
    }
    actuated_rest_lengths(springs_, rest0_, act, actuation_max_, actuated_);
    set_rest_lengths(actuated_);
  }
  void step() override {
    api_.step(self_);
    refresh();
  }
  void substep(double h) override {
    api_.substep(self_, h);
    refresh();
  }
  const BodyState& state() const override { return state_; }
  void set_state(const BodyState& state) override {
    state_ = state;
    animat_state st = view(state_);
    api_.set_state(self_, &st);
    refresh();
  }

 private:
  static animat_state view(BodyState& s) {
    return {s.num_cells(), s.x.data(), s.y.data(), s.vx.data(), s.vy.data()};
  }
  void refresh() {
    animat_state st = view(state_);
    api_.get_state(self_, &st);
  }

  std::string name_;
  animat_backend_api api_;
  void* self_;
  double actuation_max_;
  std::vector<Edge> springs_;  // the scene's springs and L0 (u), for set_actuation
  std::vector<double> rest0_, actuated_;
  BodyState state_;
};

class PluginController final : public CellController {
 public:
  PluginController(const animat_controller_api& api, void* self) : api_(api), self_(self) {}
  ~PluginController() override { api_.destroy(self_); }

  std::unique_ptr<CellController> clone() const override {
    return std::make_unique<PluginController>(api_, api_.clone(self_));
  }
  void set_num_cells(int n) override { api_.set_num_cells(self_, n); }
  void copy_cell(int from, int to) override { api_.copy_cell(self_, from, to); }
  void set_output(OutputRole role, int cell, double value) override {
    api_.set_output(self_, static_cast<int>(role), cell, value);
  }
  void step(int step, const Eigen::MatrixXd& inputs, std::span<const Edge> springs) override {
    api_.step(self_, step, inputs.data(), reinterpret_cast<const int32_t*>(springs.data()),
              static_cast<int>(springs.size()));
  }
  double output(OutputRole role, int cell) const override {
    return api_.output(self_, static_cast<int>(role), cell);
  }
  void outputs(OutputRole role, std::span<double> out) const override {
    if (!api_.outputs) return CellController::outputs(role, out);
    api_.outputs(self_, static_cast<int>(role), out.data(), static_cast<int>(out.size()));
  }
  void set_silent_inputs(unsigned mask) override {
    if (api_.set_silent_inputs) api_.set_silent_inputs(self_, mask);
  }

 private:
  animat_controller_api api_;
  void* self_;
};

}  // namespace

const char* plugin_kind_name(animat_plugin_kind kind) {
  switch (kind) {
    case ANIMAT_PLUGIN_BACKEND:
      return "backend";
    case ANIMAT_PLUGIN_CONTROLLER:
      return "controller";
    case ANIMAT_PLUGIN_TASK:
      return "task";
  }
  return "unknown";
}

std::vector<fs::path> plugin_directories(const std::vector<fs::path>& extra) {
  std::vector<fs::path> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path());
    dirs.push_back(exe.parent_path().parent_path() / "lib" / "animat");  // an installed tree
  }
  if (const char* env = std::getenv("ANIMAT_PLUGIN_PATH")) {
    const std::string_view all(env);
    for (std::size_t b = 0, e; b <= all.size(); b = e + 1) {
      e = std::min(all.find(':', b), all.size());
      if (e > b) dirs.emplace_back(all.substr(b, e - b));
    }
  }
  dirs.insert(dirs.end(), extra.begin(), extra.end());
  return dirs;
}

PluginConfig::PluginConfig(const Experiment& e)
    : experiment_(e), schema_(experiment_schema(experiment_)), config_{this, &get_number} {}

int PluginConfig::get_number(const animat_config* c, const char* key, double* value) {
  const auto* self = static_cast<const PluginConfig*>(c->host);
  for (const ConfigField& f : self->schema_.fields()) {
    if (f.path != key) continue;
    if (const auto* d = std::get_if<double*>(&f.target))
      *value = **d;
    else if (const auto* i = std::get_if<int*>(&f.target))
      *value = **i;
    else if (const auto* b = std::get_if<bool*>(&f.target))
      *value = **b ? 1.0 : 0.0;
    else if (const auto* en = std::get_if<EnumBinding>(&f.target))
      *value = en->get();
    else
      return 0;
    return 1;
  }
  return 0;
}

Experiment experiment_from_config(const animat_config* config) {
  Experiment e;
  ConfigSchema schema = experiment_schema(e);
  for (const ConfigField& f : schema.fields()) {
    double v = 0;
    if (!config->get_number(config, f.path.c_str(), &v)) continue;
    if (const auto* d = std::get_if<double*>(&f.target))
      **d = v;
    else if (const auto* i = std::get_if<int*>(&f.target))
      **i = static_cast<int>(v);
    else if (const auto* b = std::get_if<bool*>(&f.target))
      **b = v != 0;
    else if (const auto* en = std::get_if<EnumBinding>(&f.target))
      en->set(static_cast<int>(v));
  }
  return e;
}

int PluginRegistry::add(animat_registrar* r, const animat_plugin_descriptor* d) {
  auto* self = static_cast<PluginRegistry*>(r->host);
  const auto refuse = [&](std::string why) {
    if (self->refusal_.empty()) self->refusal_ = std::move(why);
    return 1;
  };
  if (!d) return refuse("registered a null descriptor");
  if (d->abi_version < kOldestAbi || d->abi_version > ANIMAT_PLUGIN_ABI_VERSION)
    return refuse(fmt::format("ABI version {}, this program takes {} to {}", d->abi_version,
                              kOldestAbi, ANIMAT_PLUGIN_ABI_VERSION));
  if (!d->name || !*d->name) return refuse("a plugin without a name");
  const bool complete = (d->kind == ANIMAT_PLUGIN_BACKEND && d->backend) ||
                        (d->kind == ANIMAT_PLUGIN_CONTROLLER && d->controller) ||
                        (d->kind == ANIMAT_PLUGIN_TASK && d->task);
  if (!complete) return refuse(fmt::format("'{}': kind and callback table do not match", d->name));
  if (const PluginInfo* other = self->find(d->kind, d->name))
    return refuse(fmt::format("{} '{}' is already provided by {}", plugin_kind_name(d->kind),
                              d->name, other->file.string()));
  PluginInfo info{d->name, d->kind, d->description ? d->description : "", {}, self->loading_, d};
  for (const char* const* k = d->config_keys; k && *k; ++k) info.config_keys.emplace_back(*k);
  self->plugins_.push_back(std::move(info));
  return 0;
}

void PluginRegistry::load_file(const fs::path& file) {
  // Never dlclosed: descriptors and callback tables live as long as the process.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    problems_.push_back(fmt::format("{}: not loadable: {}", file.string(), dlerror()));
    return;
  }
  auto* entry = reinterpret_cast<animat_plugin_register_fn>(dlsym(handle, ANIMAT_PLUGIN_ENTRY));
  if (!entry) {
    problems_.push_back(fmt::format("{}: no {} entry point", file.string(), ANIMAT_PLUGIN_ENTRY));
    return;
  }
  loading_ = file;
  refusal_.clear();
  const std::size_t before = plugins_.size();
  animat_registrar r{this, &PluginRegistry::add};
  const int rc = entry(&r);
  if (!refusal_.empty()) {
    plugins_.resize(before);  // all of a refused file's plugins are skipped
    problems_.push_back(fmt::format("{}: {}", file.string(), refusal_));
  } else if (rc != 0) {
    plugins_.resize(before);
    problems_.push_back(fmt::format("{}: registration failed (returned {})", file.string(), rc));
  }
}

void PluginRegistry::load(const std::vector<fs::path>& directories) {
  for (const fs::path& dir : directories) {
    // error_code overloads throughout: a folder that cannot be read, or an entry that cannot be
    // followed (a symbolic link loop), is reported and skipped, never thrown.
    std::error_code ec;
    std::vector<fs::path> files;
    fs::directory_iterator it(dir, ec);
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
      problems_.push_back(
          fmt::format("{}: cannot read the folder: {}", dir.string(), ec.message()));
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
      if (it->path().extension() != ".so") continue;
      std::error_code type_ec;
      const fs::file_status st = it->status(type_ec);
      if (type_ec)
        problems_.push_back(
            fmt::format("{}: cannot follow: {}", it->path().string(), type_ec.message()));
      else if (!fs::is_directory(st))
        files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) load_file(f);
  }
}

const PluginInfo* PluginRegistry::find(animat_plugin_kind kind, std::string_view name) const {
  for (const PluginInfo& p : plugins_)
    if (p.kind == kind && p.name == name) return &p;
  return nullptr;
}

const PluginInfo& PluginRegistry::require(animat_plugin_kind kind, std::string_view name) const {
  if (const PluginInfo* p = find(kind, name)) return *p;
  std::string known;
  for (const PluginInfo& p : plugins_)
    if (p.kind == kind) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError(fmt::format("{}: unknown {} '{}' (known: {}; see animat plugins)",
                               plugin_kind_name(kind), plugin_kind_name(kind), name,
                               known.empty() ? "none loaded" : known));
}

std::unique_ptr<PhysicsBackend> PluginRegistry::backend(std::string_view name,
                                                        const Experiment& e) const {
  const PluginInfo& p = require(ANIMAT_PLUGIN_BACKEND, name);
  const PluginConfig config(e);
  void* self = p.descriptor->backend->create(config.get());
  if (!self) throw InputError(fmt::format("backend '{}': could not be created", name));
  return std::make_unique<PluginBackend>(p.name,
                                         table(p.descriptor->backend, p.descriptor->abi_version,
                                               offsetof(animat_backend_api, set_actuation)),
                                         self, e.model.physics.actuation_max);
}

std::unique_ptr<CellController> PluginRegistry::controller(std::string_view name,
                                                           const Experiment& e,
                                                           const Genome& genome) const {
  const PluginInfo& p = require(ANIMAT_PLUGIN_CONTROLLER, name);
  std::vector<animat_element> elements;
  for (const Element& el : genome.elements)
    elements.push_back({type_letter(el.type), el.sign, el.role, el.coords[0], el.coords[1]});
  const PluginConfig config(e);
  void* self = p.descriptor->controller->create(config.get(), elements.data(),
                                                static_cast<int>(elements.size()),
                                                e.model.development.max_cells);
  if (!self) throw InputError(fmt::format("controller '{}': could not be created", name));
  return std::make_unique<PluginController>(
      table(p.descriptor->controller, p.descriptor->abi_version,
            offsetof(animat_controller_api, outputs)),
      self);
}

TaskRules PluginRegistry::task(std::string_view name, const Experiment& e) const {
  const animat_task_api* api = require(ANIMAT_PLUGIN_TASK, name).descriptor->task;
  auto config = std::make_shared<PluginConfig>(e);
  return {std::clamp(api->food_tests, 0, kNumFoodTests), [api, config](const Evaluation& ev) {
            const animat_test_results r{ev.displacement, kNumFoodTests, ev.remaining.data(),
                                        ev.food_steps.data()};
            return api->fitness(config->get(), &r);
          }};
}

}  // namespace animat

#include "plugins/plugin_registry.h"

#include <dlfcn.h>
#include <elf.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "base/input_error.h"
#include "engine/model/force_laws.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

static_assert(sizeof(Edge) == 2 * sizeof(int32_t), "springs cross the ABI as int32 pairs");

constexpr std::uint32_t kOldestAbi = 1;

// A plugin's callback table as this program reads it: an older ABI's table ends before the
// callbacks added later, which then read as NULL. size_before[k] is the table's size in ABI
// k + 1 (k = 0, 1, 2).
template <typename Api>
Api table(const Api* from, std::uint32_t abi, std::array<std::size_t, 3> size_before) {
  Api api{};
  std::memcpy(&api, from, abi >= 4 ? sizeof(Api) : size_before[abi - 1]);
  return api;
}

animat_backend_api backend_table(const animat_plugin_descriptor& d) {
  constexpr std::size_t v1 = offsetof(animat_backend_api, set_actuation);
  constexpr std::size_t v2 = offsetof(animat_backend_api, configure);
  constexpr std::size_t v3 = offsetof(animat_backend_api, batches);
  return table(d.backend, d.abi_version, {v1, v2, v3});
}
animat_controller_api controller_table(const animat_plugin_descriptor& d) {
  constexpr std::size_t v1 = offsetof(animat_controller_api, outputs);
  constexpr std::size_t v2 = offsetof(animat_controller_api, configure);
  return table(d.controller, d.abi_version, {v1, v2, sizeof(animat_controller_api)});
}
animat_task_api task_table(const animat_plugin_descriptor& d) {
  constexpr std::size_t v2 = offsetof(animat_task_api, configure);
  return table(d.task, d.abi_version, {v2, v2, sizeof(animat_task_api)});
}

// The first callback a table lacks (NULL) that the host would call, or a group of optional ones
// given in part; "" when the table is whole. Such a plugin is refused when it registers, before
// any call could reach a NULL pointer.
std::string missing_callback(const animat_plugin_descriptor& d) {
  const auto first_null = [](std::initializer_list<std::pair<const char*, const void*>> fns) {
    for (const auto& [name, fn] : fns)
      if (!fn) return std::string(name);
    return std::string();
  };
  // All or none of a group: the name of a missing one when some are given.
  const auto partial = [&](std::initializer_list<std::pair<const char*, const void*>> fns) {
    bool any = false;
    for (const auto& f : fns) any = any || f.second;
    return any ? first_null(fns) : std::string();
  };
  const auto fn = [](auto* f) { return reinterpret_cast<const void*>(f); };
  std::string m;
  if (d.kind == ANIMAT_PLUGIN_BACKEND) {
    const animat_backend_api a = backend_table(d);
    m = first_null({{"create", fn(a.create)},
                    {"destroy", fn(a.destroy)},
                    {"set_scene", fn(a.set_scene)},
                    {"set_rest_lengths", fn(a.set_rest_lengths)},
                    {"step", fn(a.step)},
                    {"substep", fn(a.substep)},
                    {"get_state", fn(a.get_state)},
                    {"set_state", fn(a.set_state)}});
    if (m.empty())
      m = partial({{"configure", fn(a.configure)},
                   {"release", fn(a.release)},
                   {"create_configured", fn(a.create_configured)}});
    if (m.empty())
      m = partial({{"batches", fn(a.batches)},
                   {"create_batch", fn(a.create_batch)},
                   {"destroy_batch", fn(a.destroy_batch)},
                   {"batch_set_state", fn(a.batch_set_state)},
                   {"batch_set_rest_lengths", fn(a.batch_set_rest_lengths)},
                   {"batch_step", fn(a.batch_step)},
                   {"batch_get_state", fn(a.batch_get_state)},
                   {"batch_retire", fn(a.batch_retire)}});
  } else if (d.kind == ANIMAT_PLUGIN_CONTROLLER) {
    const animat_controller_api a = controller_table(d);
    m = first_null({{"create", fn(a.create)},
                    {"destroy", fn(a.destroy)},
                    {"clone", fn(a.clone)},
                    {"set_num_cells", fn(a.set_num_cells)},
                    {"copy_cell", fn(a.copy_cell)},
                    {"set_output", fn(a.set_output)},
                    {"step", fn(a.step)},
                    {"output", fn(a.output)}});
    if (m.empty())
      m = partial({{"configure", fn(a.configure)},
                   {"release", fn(a.release)},
                   {"create_configured", fn(a.create_configured)}});
  } else if (d.kind == ANIMAT_PLUGIN_TASK) {
    const animat_task_api a = task_table(d);
    m = first_null({{"fitness", fn(a.fitness)}});
    if (m.empty())
      m = partial({{"configure", fn(a.configure)},
                   {"release", fn(a.release)},
                   {"fitness_configured", fn(a.fitness_configured)}});
  }
  return m;
}

// Why an ELF file is not whole (cut short in a copy or a download), or "": dlopen maps its
// segments past the end of such a file, and touching them ends the process (SIGBUS). Files
// that are not ELF are left to dlopen, which refuses them cleanly.
std::string truncated_elf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  Elf64_Ehdr h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h)) return "";
  if (std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0 || h.e_ident[EI_CLASS] != ELFCLASS64) return "";
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) return "";
  const auto past = [&](std::uint64_t offset, std::uint64_t bytes) {
    return offset > size || bytes > size - offset;
  };
  const auto cut = [&](std::uint64_t needed) {
    return fmt::format("a truncated shared object ({} bytes; it needs {})", size, needed);
  };
  if (past(h.e_phoff, std::uint64_t{h.e_phnum} * h.e_phentsize))
    return cut(h.e_phoff + std::uint64_t{h.e_phnum} * h.e_phentsize);
  if (h.e_shoff && past(h.e_shoff, std::uint64_t{h.e_shnum} * h.e_shentsize))
    return cut(h.e_shoff + std::uint64_t{h.e_shnum} * h.e_shentsize);
  if (h.e_phentsize != sizeof(Elf64_Phdr)) return "";
  in.seekg(static_cast<std::streamoff>(h.e_phoff));
  for (int k = 0; k < h.e_phnum; ++k) {
    Elf64_Phdr ph{};
    if (!in.read(reinterpret_cast<char*>(&ph), sizeof ph)) return cut(h.e_phoff);
    if (ph.p_type == PT_LOAD && past(ph.p_offset, ph.p_filesz))
      return cut(ph.p_offset + ph.p_filesz);
  }
  return "";
}

// A plugin's configuration (ABI 3 configure), released with the parts that made it.
class Configured {
 public:
  Configured(void* (*configure)(const animat_config*), void (*release)(void*),
             const PluginConfig& config, std::string_view what)
      : release_(release) {
    if (!configure) return;
    self_ = configure(config.get());
    if (!self_) throw InputError(could_not(what, "be configured", config));
  }
  ~Configured() {
    if (self_) release_(self_);
  }
  Configured(const Configured&) = delete;
  Configured& operator=(const Configured&) = delete;
  const void* get() const { return self_; }

  static std::string could_not(std::string_view what, std::string_view verb,
                               const PluginConfig& config) {
    const std::string why = config.take_report();
    return why.empty() ? fmt::format("{}: could not {}", what, verb)
                       : fmt::format("{} (plugin {}: could not {})", why, what, verb);
  }

 private:
  void (*release_)(void*) = nullptr;
  void* self_ = nullptr;
};

// A batch behind the C table (ABI 4). Each live lane's state is copied back after every step.
class PluginBatch final : public BatchPhysics {
 public:
  PluginBatch(const animat_backend_api& api, void* self, int lanes, const BodyState& start)
      : api_(api), self_(self), states_(lanes, start), live_(lanes, 1) {}
  ~PluginBatch() override { api_.destroy_batch(self_); }

  int lanes() const override { return static_cast<int>(states_.size()); }
  void set_state(int lane, const BodyState& state) override {
    states_[lane] = state;
    animat_state st = view(states_[lane]);
    api_.batch_set_state(self_, lane, &st);
  }
  void set_rest_lengths(int lane, std::span<const double> rest) override {
    api_.batch_set_rest_lengths(self_, lane, rest.data(), static_cast<int>(rest.size()));
  }
  void set_actuation(int lane, std::span<const double> act) override {
    api_.batch_set_actuation(self_, lane, act.data(), static_cast<int>(act.size()));
  }
  void step() override {
    api_.batch_step(self_);
    for (int l = 0; l < lanes(); ++l) {
      if (!live_[l]) continue;
      animat_state st = view(states_[l]);
      api_.batch_get_state(self_, l, &st);
    }
  }
  const BodyState& state(int lane) const override { return states_[lane]; }
  void retire(int lane) override {
    live_[lane] = 0;
    api_.batch_retire(self_, lane);
  }

 private:
  static animat_state view(BodyState& s) {
    return {s.num_cells(), s.x.data(), s.y.data(), s.vx.data(), s.vy.data()};
  }
  animat_backend_api api_;
  void* self_;
  std::vector<BodyState> states_;
  std::vector<char> live_;
};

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
  bool batches() const override { return api_.batches && api_.batches(self_) != 0; }
  std::unique_ptr<BatchPhysics> make_batch(int lanes) const override {
    if (!batches()) return nullptr;
    // NULL is create_batch's failure: the backend said it batches now, so it is an error.
    void* batch = api_.create_batch(self_, lanes);
    if (!batch)
      throw InputError(
          fmt::format("backend '{}': could not create a batch of {} lanes", name_, lanes));
    return std::make_unique<PluginBatch>(api_, batch, lanes, state_);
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
  PluginController(std::string name, const animat_controller_api& api, void* self)
      : name_(std::move(name)), api_(api), self_(self) {}
  ~PluginController() override { api_.destroy(self_); }

  std::unique_ptr<CellController> clone() const override {
    void* copy = api_.clone(self_);
    if (!copy) throw InputError(fmt::format("controller '{}': could not clone one", name_));
    return std::make_unique<PluginController>(name_, api_, copy);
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
  std::string name_;
  animat_controller_api api_;
  void* self_;
};

const char* file_type_name(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    default:
      return "not a plain file";
  }
}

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
  // Names are keys of experiment files and lines of `animat plugins`: one short word.
  const std::string_view name(d->name);
  if (name.size() > 64 || std::any_of(name.begin(), name.end(), [](char c) {
        return static_cast<unsigned char>(c) <= ' ' || c == 0x7f;
      }))
    return refuse("a plugin name with spaces or control characters, or longer than 64 bytes");
  const bool complete = (d->kind == ANIMAT_PLUGIN_BACKEND && d->backend) ||
                        (d->kind == ANIMAT_PLUGIN_CONTROLLER && d->controller) ||
                        (d->kind == ANIMAT_PLUGIN_TASK && d->task);
  if (!complete) return refuse(fmt::format("'{}': kind and callback table do not match", d->name));
  if (const PluginInfo* other = self->find(d->kind, d->name))
    return refuse(fmt::format("{} '{}' is already provided by {}", plugin_kind_name(d->kind),
                              d->name, other->file.string()));
  if (d->kind == ANIMAT_PLUGIN_TASK && (d->task->food_tests < 0 || d->task->food_tests > 4))
    return refuse(
        fmt::format("'{}': food_tests {} is not between 0 and 4", d->name, d->task->food_tests));
  if (const std::string m = missing_callback(*d); !m.empty())
    return refuse(
        fmt::format("'{}': callback {} is NULL (required, or one of a group given in "
                    "part)",
                    d->name, m));
  PluginInfo info{d->name, d->kind,        d->description ? d->description : "",
                  {},      self->loading_, d->abi_version};
  for (const char* const* k = d->config_keys; k && *k; ++k) info.config_keys.emplace_back(*k);
  if (d->kind == ANIMAT_PLUGIN_BACKEND) info.backend = backend_table(*d);
  if (d->kind == ANIMAT_PLUGIN_CONTROLLER) info.controller = controller_table(*d);
  if (d->kind == ANIMAT_PLUGIN_TASK) info.task = task_table(*d);
  self->plugins_.push_back(std::move(info));
  return 0;
}

void PluginRegistry::load_file(const fs::path& file) {
  // Regular files only: dlopen of a FIFO waits for a writer forever, and a device is no library.
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec) {
    problems_.push_back(fmt::format("{}: cannot follow: {}", file.string(), ec.message()));
    return;
  }
  if (!fs::is_regular_file(st)) {
    problems_.push_back(
        fmt::format("{}: not a regular file ({})", file.string(), file_type_name(st.type())));
    return;
  }
  // A folder named twice (ANIMAT_PLUGIN_PATH=P:P), or a file reached by two names (a link), is
  // one library: its plugins are not duplicates of themselves.
  struct stat id {};
  if (::stat(file.c_str(), &id) == 0 && !seen_.insert({id.st_dev, id.st_ino}).second) return;
  if (const std::string cut = truncated_elf(file); !cut.empty()) {
    problems_.push_back(fmt::format("{}: not loadable: {}", file.string(), cut));
    return;
  }
  // Never dlclosed: the callbacks live as long as the process.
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
  // An entry point must not throw (it is C), but one written in C++ may: it fails like any other.
  int rc = 0;
  std::string threw;
  try {
    rc = entry(&r);
  } catch (const std::exception& e) {
    threw = e.what();
  } catch (...) {
    threw = "an exception that is not a std::exception";
  }
  if (!threw.empty()) {
    plugins_.resize(before);
    problems_.push_back(fmt::format("{}: registration threw: {}", file.string(), threw));
  } else if (!refusal_.empty()) {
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
      // A folder named *.so is passed over; load_file reports any other file it cannot take.
      std::error_code type_ec;
      if (!it->is_directory(type_ec) || type_ec) files.push_back(it->path());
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

namespace {

// Does a plugin's config key pattern ("physics.spring_k", "grn.*", "*") take this key?
bool matches(std::string_view pattern, std::string_view key) {
  if (pattern.ends_with('*')) return key.starts_with(pattern.substr(0, pattern.size() - 1));
  return pattern == key;
}

// A plugin of ABI 1 or 2 reads numbers only: the lists and texts among its keys that the
// experiment sets would be lost, so they are refused.
void check_numbers_only(const PluginInfo& p, const Experiment& e) {
  if (p.abi_version >= 3) return;
  Experiment copy = e;
  const ConfigSchema schema = experiment_schema(copy);
  for (const ConfigField& f : schema.fields()) {
    const bool number =
        std::holds_alternative<double*>(f.target) || std::holds_alternative<int*>(f.target) ||
        std::holds_alternative<bool*>(f.target) || std::holds_alternative<EnumBinding>(f.target);
    if (number || !e.where.contains(f.path)) continue;
    for (const std::string& k : p.config_keys)
      if (matches(k, f.path))
        throw InputError(fmt::format(
            "{}: {}: {} '{}' was built for ABI {}, which carries numbers only; it cannot read this "
            "key (rebuild it against ABI {})",
            e.location(f.path), f.path, plugin_kind_name(p.kind), p.name, p.abi_version,
            ANIMAT_PLUGIN_ABI_VERSION));
  }
}

class PluginParts final : public Parts {
 public:
  PluginParts(const PluginInfo& backend, const PluginInfo& controller, const PluginInfo& task,
              const Experiment& e)
      : config_(std::make_shared<PluginConfig>(e)),
        backend_name_(backend.name),
        controller_name_(controller.name),
        backend_api_(backend.backend),
        controller_api_(controller.controller),
        task_api_(task.task),
        actuation_max_(e.model.physics.actuation_max),
        max_cells_(e.model.development.max_cells),
        backend_config_(backend_api_.create_configured ? backend_api_.configure : nullptr,
                        backend_api_.release, *config_, "backend '" + backend.name + "'"),
        controller_config_(controller_api_.create_configured ? controller_api_.configure : nullptr,
                           controller_api_.release, *config_,
                           "controller '" + controller.name + "'"),
        task_config_(std::make_shared<Configured>(
            task_api_.fitness_configured ? task_api_.configure : nullptr, task_api_.release,
            *config_, "task '" + task.name + "'")) {
    const animat_task_api api = task_api_;
    const std::shared_ptr<const PluginConfig> config = config_;
    const std::shared_ptr<const Configured> configured = task_config_;
    task_.food_tests = std::clamp(api.food_tests, 0, kNumFoodTests);
    const std::string what = "task '" + task.name + "'";
    task_.fitness = [api, config, configured, what](const Evaluation& ev) {
      const animat_test_results r{ev.displacement, kNumFoodTests, ev.remaining.data(),
                                  ev.food_steps.data()};
      const double f = configured->get() ? api.fitness_configured(configured->get(), &r)
                                         : api.fitness(config->get(), &r);
      // NaN is the fitness callbacks' failure: it would rank as no number does.
      if (std::isnan(f))
        throw InputError(Configured::could_not(what, "compute a fitness", *config));
      return f;
    };
  }

  std::unique_ptr<PhysicsBackend> backend() const override {
    void* self = backend_config_.get() ? backend_api_.create_configured(backend_config_.get())
                                       : backend_api_.create(config_->get());
    if (!self)
      throw InputError(
          Configured::could_not("backend '" + backend_name_ + "'", "create one", *config_));
    return std::make_unique<PluginBackend>(backend_name_, backend_api_, self, actuation_max_);
  }

  std::unique_ptr<CellController> controller(const Genome& genome) const override {
    std::vector<animat_element> elements;
    elements.reserve(genome.elements.size());
    for (const Element& el : genome.elements)
      elements.push_back({type_letter(el.type), el.sign, el.role, el.coords[0], el.coords[1]});
    const int n = static_cast<int>(elements.size());
    void* self = controller_config_.get()
                     ? controller_api_.create_configured(controller_config_.get(), elements.data(),
                                                         n, max_cells_)
                     : controller_api_.create(config_->get(), elements.data(), n, max_cells_);
    if (!self)
      throw InputError(
          Configured::could_not("controller '" + controller_name_ + "'", "create one", *config_));
    return std::make_unique<PluginController>(controller_name_, controller_api_, self);
  }

  const TaskRules& task() const override { return task_; }

 private:
  std::shared_ptr<const PluginConfig> config_;  // the tasks' fitness holds it too
  std::string backend_name_, controller_name_;
  animat_backend_api backend_api_;
  animat_controller_api controller_api_;
  animat_task_api task_api_;
  double actuation_max_;
  int max_cells_;
  Configured backend_config_, controller_config_;
  std::shared_ptr<const Configured> task_config_;
  TaskRules task_;
};

}  // namespace

std::unique_ptr<const Parts> PluginRegistry::parts(const Experiment& e) const {
  const PluginInfo& backend = require(ANIMAT_PLUGIN_BACKEND, e.backend);
  const PluginInfo& controller = require(ANIMAT_PLUGIN_CONTROLLER, e.scene.controller);
  const PluginInfo& task = require(ANIMAT_PLUGIN_TASK, e.task);
  for (const PluginInfo* p : {&backend, &controller, &task}) check_numbers_only(*p, e);
  return std::make_unique<PluginParts>(backend, controller, task, e);
}

}  // namespace animat

// Loading plugin libraries: the folders searched, each file checked before dlopen, and each
// descriptor checked when it registers.
#include <dlfcn.h>
#include <elf.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "plugins/plugin_registry.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

// The callbacks of a table the host would call that are NULL, by the ABI's list of each kind;
// "" when the table is whole. Such a plugin is refused when it registers, before any call could
// reach a NULL pointer.
std::string first_null(std::initializer_list<std::pair<const char*, const void*>> fns,
                       std::string_view unused = "") {
  for (const auto& [name, fn] : fns)
    if (!fn && name != unused) return name;
  return "";
}
#define ANIMAT_CALLBACK_ENTRY(name) {#name, reinterpret_cast<const void*>(a.name)},

std::string missing_callback(const animat_plugin_descriptor& d) {
  if (d.kind == ANIMAT_PLUGIN_BACKEND) {
    const animat_backend_api& a = *d.backend;
    const bool actuation = a.capabilities & ANIMAT_BACKEND_ACTUATION;
    return first_null({ANIMAT_BACKEND_CALLBACKS(ANIMAT_CALLBACK_ENTRY)},
                      actuation ? "" : "set_actuation");
  }
  if (d.kind == ANIMAT_PLUGIN_CONTROLLER) {
    const animat_controller_api& a = *d.controller;
    return first_null({ANIMAT_CONTROLLER_CALLBACKS(ANIMAT_CALLBACK_ENTRY)});
  }
  const animat_task_api& a = *d.task;
  return first_null({ANIMAT_TASK_CALLBACKS(ANIMAT_CALLBACK_ENTRY)});
}
#undef ANIMAT_CALLBACK_ENTRY

// Each list names every callback of its table: a table that grows without its list fails here.
#define ANIMAT_COUNT(name) +1
static_assert(sizeof(animat_backend_api) ==
              offsetof(animat_backend_api, configure) +
                  (0 ANIMAT_BACKEND_CALLBACKS(ANIMAT_COUNT)) * sizeof(void (*)()));
static_assert(sizeof(animat_controller_api) ==
              (0 ANIMAT_CONTROLLER_CALLBACKS(ANIMAT_COUNT)) * sizeof(void (*)()));
static_assert(sizeof(animat_task_api) ==
              offsetof(animat_task_api, configure) +
                  (0 ANIMAT_TASK_CALLBACKS(ANIMAT_COUNT)) * sizeof(void (*)()));
#undef ANIMAT_COUNT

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
  // The descriptor's own layout is the same in every ABI, its tables are not: nothing past the
  // version is read from another ABI's descriptor.
  if (d->abi_version != ANIMAT_PLUGIN_ABI_VERSION)
    return refuse(
        fmt::format("built for plugin ABI {}; this program takes ABI {} only (rebuild "
                    "it against ABI {}: plugins/animat_plugin.h)",
                    d->abi_version, ANIMAT_PLUGIN_ABI_VERSION, ANIMAT_PLUGIN_ABI_VERSION));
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
                              d->name,
                              other->built_in ? "the program itself" : other->file.string()));
  if (d->kind == ANIMAT_PLUGIN_TASK && (d->task->food_tests < 0 || d->task->food_tests > 4))
    return refuse(
        fmt::format("'{}': food_tests {} is not between 0 and 4", d->name, d->task->food_tests));
  if (const std::string m = missing_callback(*d); !m.empty())
    return refuse(
        fmt::format("'{}': callback {} is NULL (every callback is required but those its "
                    "capabilities leave unused)",
                    d->name, m));
  PluginInfo info{d->name, d->kind,        d->description ? d->description : "",
                  {},      self->loading_, d->abi_version};
  for (const char* const* k = d->config_keys; k && *k; ++k) info.config_keys.emplace_back(*k);
  if (d->kind == ANIMAT_PLUGIN_BACKEND) info.backend = *d->backend;
  if (d->kind == ANIMAT_PLUGIN_CONTROLLER) info.controller = *d->controller;
  if (d->kind == ANIMAT_PLUGIN_TASK) info.task = *d->task;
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

}  // namespace animat

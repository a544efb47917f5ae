#include "plugin/catalog.hpp"

#include <spdlog/spdlog.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <boost/system/system_error.hpp>
#include <chrono>
#include <cstring>
#include <thread>

namespace vertisim::plugin {

// A loaded library; destroying it unloads the code.
class LoadedLibrary {
 public:
  explicit LoadedLibrary(boost::dll::shared_library library) : library_(std::move(library)) {}
  const boost::dll::shared_library& library() const { return library_; }

 private:
  boost::dll::shared_library library_;
};

namespace {

constexpr int kKindCount = static_cast<int>(sdk::PluginKind::planner) + 1;

// Boost.DLL puts dlerror's text in parentheses; keep just that, it says what went wrong.
std::string dlopen_reason(const std::string& what) {
  const std::string marker = "dlerror system message: ";
  const auto at = what.find(marker);
  if (at == std::string::npos) return what;
  std::string reason = what.substr(at + marker.size());
  if (!reason.empty() && reason.back() == ')') reason.pop_back();
  return reason;
}

bool is_library_file(const std::filesystem::path& p) {
  const std::string name = p.filename().string();
  return name.size() > 3 && (name.ends_with(".so") || name.find(".so.") != std::string::npos);
}

// Why an entry is malformed, or "" when it is fine.
std::string check_entry(const sdk::PluginEntry& e, std::size_t index) {
  if (e.name == nullptr || *e.name == '\0')
    return "entry " + std::to_string(index) + " has no name";
  const std::string name = e.name;
  const auto kind_value = static_cast<std::uint32_t>(e.kind);
  if (kind_value >= static_cast<std::uint32_t>(kKindCount)) {
    return "plugin '" + name + "' declares unknown kind " + std::to_string(kind_value);
  }
  const std::string prefix = std::string(sdk::to_string(e.kind)) + ".";
  if (!name.starts_with(prefix) || name.size() == prefix.size()) {
    return "plugin '" + name + "' is a " + sdk::to_string(e.kind) +
           " plugin, so its name must start with '" + prefix + "'";
  }
  if (e.version == nullptr || e.summary == nullptr)
    return "plugin '" + name + "' has no version or summary";
  if (e.create == nullptr || e.destroy == nullptr) return "plugin '" + name + "' has no factory";
  return {};
}

const char* or_empty(const char* s) {
  return s == nullptr ? "" : s;
}

// Reads the declared parameters of `e` into `out`; returns why they are malformed, or "".
std::string read_parameters(const sdk::PluginEntry& e, std::vector<ParamInfo>& out) {
  const std::string name = e.name;
  sdk::ParamSpecList list;
  try {
    list = e.parameters();
  } catch (...) {
    return "plugin '" + name + "': its parameters() threw an exception";
  }
  if (list.count > 0 && list.items == nullptr)
    return "plugin '" + name + "' declares " + std::to_string(list.count) +
           " parameters but no list";
  for (std::uint32_t i = 0; i < list.count; ++i) {
    const sdk::ParamSpec& spec = list.items[i];
    if (spec.name == nullptr || *spec.name == '\0')
      return "plugin '" + name + "': declared parameter " + std::to_string(i) + " has no name";
    ParamInfo p{spec.name,
                spec.kind,
                or_empty(spec.unit),
                or_empty(spec.fallback),
                or_empty(spec.range),
                or_empty(spec.doc)};
    if (static_cast<std::uint32_t>(spec.kind) >= sdk::kParamKindCount)
      return "plugin '" + name + "': parameter '" + p.name + "' has unknown kind " +
             std::to_string(static_cast<std::uint32_t>(spec.kind));
    if (spec.kind == sdk::ParamKind::quantity && !sdk::find_unit(p.unit))
      return "plugin '" + name + "': quantity parameter '" + p.name + "' has unknown unit '" +
             p.unit + "'";
    for (const auto& earlier : out) {
      if (earlier.name == p.name)
        return "plugin '" + name + "' declares parameter '" + p.name + "' twice";
    }
    out.push_back(std::move(p));
  }
  return {};
}

// Loads `file` in a child process and says what went wrong, "" when it loaded (or was refused
// the normal way, which the parent then finds again).
std::string probe_in_child(const std::filesystem::path& file) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return "";  // cannot probe: load it in process as without probing
  if (pid == 0) {
    // The child: no output of its own, default signal actions, just the load.
    for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) ::signal(sig, SIG_DFL);
    spdlog::set_level(spdlog::level::off);
    PluginCatalog probe;
    probe.load_library(file);
    ::_exit(0);
  }
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return "hung for 10 s while loading (a static constructor or the manifest hook)";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (WIFSIGNALED(status))
    return "crashed while loading, killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + "): its static constructors or manifest hook";
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "ended the process with exit status " + std::to_string(WEXITSTATUS(status)) +
           " while loading: its static constructors or manifest hook";
  return "";
}

}  // namespace

void rethrow_as_plugin_error(std::string_view plugin, std::string_view instance,
                             std::string_view operation) {
  // Copy whatever the plugin threw into a host-owned exception: the original object's code
  // lives in the plugin library, which may be unloaded before the error is reported.
  const std::string who = "plugin '" + std::string(plugin) + "'" +
                          (instance.empty() ? std::string() : " (" + std::string(instance) + ")");
  try {
    throw;
  } catch (const sdk::ParamError& e) {
    throw sdk::ParamError(e.mark(), e.key_path(), e.problem(), e.hint());
  } catch (const PluginError& e) {
    throw PluginError(e.what());
  } catch (const std::exception& e) {
    throw PluginError(who + " failed in " + std::string(operation) + ": " + e.what());
  } catch (...) {
    throw PluginError(who + " failed in " + std::string(operation) +
                      " with an exception that is not a std::exception");
  }
}

PluginCatalog::PluginCatalog() = default;
PluginCatalog::~PluginCatalog() = default;
PluginCatalog::PluginCatalog(PluginCatalog&&) noexcept = default;
PluginCatalog& PluginCatalog::operator=(PluginCatalog&&) noexcept = default;

void PluginCatalog::scan(const std::vector<SearchFolder>& folders) {
  for (const auto& folder : folders) {
    folders_.push_back(folder);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder.folder, ec)) {
      spdlog::debug("plugin folder {} ({}) does not exist", folder.folder.string(), folder.origin);
      continue;
    }
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(folder.folder, ec)) {
      if (is_library_file(e.path()) && !e.is_directory()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // the same order on every machine
    for (const auto& file : files) {
      const std::string name = file.filename().string();
      if (std::find(loaded_file_names_.begin(), loaded_file_names_.end(), name) !=
          loaded_file_names_.end()) {
        shadowed_.push_back(file);
        continue;
      }
      if (probe_) {
        if (std::string why = probe_in_child(file); !why.empty()) {
          refuse(file, why);
          continue;
        }
      }
      load_library(file);
    }
  }
}

void PluginCatalog::refuse(const std::filesystem::path& file, std::string reason) {
  spdlog::debug("refused plugin library {}: {}", file.string(), reason);
  refusals_.push_back({file, std::move(reason)});
}

bool PluginCatalog::load_library(const std::filesystem::path& file) {
  const std::string path = file.string();
  const PluginActivity activity(path, "", "loading");  // named if its constructors crash
  boost::dll::shared_library library;
  try {
    library.load(boost::dll::fs::path(file.string()),
                 boost::dll::load_mode::rtld_local | boost::dll::load_mode::rtld_now);
  } catch (const std::exception& e) {
    refuse(file, "not a loadable library: " + dlopen_reason(e.what()));
    return false;
  }
  if (!library.has(sdk::kManifestSymbol)) {
    refuse(file, std::string("no '") + sdk::kManifestSymbol +
                     "' symbol: not a VertiSim++ plugin library (declare its plugins with "
                     "VERTISIM_PLUGINS)");
    return false;
  }
  const auto manifest_hook = library.get<const sdk::PluginManifest*()>(sdk::kManifestSymbol);
  const sdk::PluginManifest* manifest = nullptr;
  try {
    manifest = manifest_hook();
  } catch (...) {
    refuse(file, "the manifest hook threw an exception");
    return false;
  }
  if (manifest == nullptr) {
    refuse(file, "the manifest hook returned no manifest");
    return false;
  }
  // The handshake: nothing past these three fields is read unless they match.
  if (manifest->abi_version != sdk::kAbiVersion) {
    refuse(file, "built against SDK ABI version " + std::to_string(manifest->abi_version) +
                     ", this host speaks version " + std::to_string(sdk::kAbiVersion) +
                     ": rebuild the plugin against this SDK");
    return false;
  }
  if (manifest->manifest_size != sizeof(sdk::PluginManifest)) {
    refuse(file, "manifest is " + std::to_string(manifest->manifest_size) +
                     " bytes, this host expects " + std::to_string(sizeof(sdk::PluginManifest)) +
                     ": built with an incompatible SDK");
    return false;
  }
  if (manifest->entry_size != sizeof(sdk::PluginEntry)) {
    refuse(file, "plugin entries are " + std::to_string(manifest->entry_size) +
                     " bytes, this host expects " + std::to_string(sizeof(sdk::PluginEntry)) +
                     ": built with an incompatible SDK");
    return false;
  }
  if (manifest->entry_count == 0 || manifest->entries == nullptr) {
    refuse(file, "the manifest declares no plugins");
    return false;
  }
  std::vector<std::string> names;
  std::vector<std::vector<ParamInfo>> declared(manifest->entry_count);
  for (std::uint32_t i = 0; i < manifest->entry_count; ++i) {
    const sdk::PluginEntry& e = manifest->entries[i];
    if (std::string why = check_entry(e, i); !why.empty()) {
      refuse(file, why);
      return false;
    }
    if (e.parameters != nullptr) {
      if (std::string why = read_parameters(e, declared[i]); !why.empty()) {
        refuse(file, why);
        return false;
      }
    }
    const std::string name = e.name;
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      refuse(file, "duplicate plugin name '" + name + "' within the library");
      return false;
    }
    if (const PluginInfo* earlier = find(name)) {
      refuse(file, "duplicate plugin name '" + name + "': already provided by " +
                       earlier->library.string());
      return false;
    }
    names.push_back(name);
  }

  auto loaded = std::make_shared<const LoadedLibrary>(std::move(library));
  for (std::uint32_t i = 0; i < manifest->entry_count; ++i) {
    const sdk::PluginEntry& e = manifest->entries[i];
    plugins_.push_back({e.name, e.kind, e.version, e.summary, file, e.parameters != nullptr,
                        std::move(declared[i])});
    offers_.push_back({&e, loaded});
  }
  loaded_file_names_.push_back(file.filename().string());
  spdlog::debug("loaded plugin library {} ({} plugins)", file.string(), manifest->entry_count);
  return true;
}

const PluginInfo* PluginCatalog::find(std::string_view name) const {
  for (const auto& p : plugins_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

PluginCatalog::Created PluginCatalog::create_configured(std::string_view name, sdk::PluginKind kind,
                                                        const sdk::PluginContext& context,
                                                        const sdk::SourceMark& where) const {
  const std::string key =
      context.instance.empty() ? std::string("plugin") : context.instance + ".plugin";
  std::size_t index = plugins_.size();
  for (std::size_t i = 0; i < plugins_.size(); ++i) {
    if (plugins_[i].name == name) index = i;
  }
  if (index == plugins_.size()) {
    std::vector<std::string> same_kind;
    for (const auto& p : plugins_) {
      if (p.kind == kind) same_kind.push_back(p.name);
    }
    const auto guess = sdk::closest_match(name, same_kind);
    std::string hint = guess ? "did you mean '" + *guess + "'? " : std::string();
    if (same_kind.empty()) {
      hint += std::string("no ") + sdk::to_string(kind) +
              " plugin was found; check the plugin search path";
    } else {
      hint += std::string("available ") + sdk::to_string(kind) + " plugins:";
      for (const auto& n : same_kind) hint += " " + n;
    }
    if (!refusals_.empty())
      hint +=
          " (" + std::to_string(refusals_.size()) + " libraries refused, see `vertisim plugins`)";
    if (!folders_.empty()) {
      hint += "; folders searched:";
      for (std::size_t i = 0; i < folders_.size(); ++i) {
        std::error_code ec;
        const bool found = std::filesystem::is_directory(folders_[i].folder, ec);
        hint += std::string(i == 0 ? " " : ", ") + folders_[i].folder.string() + " (" +
                folders_[i].origin + (found ? ")" : ", missing)");
      }
    }
    throw sdk::ParamError(where, key, "unknown plugin '" + std::string(name) + "'", hint);
  }
  const PluginInfo& info = plugins_[index];
  if (info.kind != kind) {
    throw sdk::ParamError(where, key,
                          "plugin '" + info.name + "' is a " + sdk::to_string(info.kind) +
                              " plugin, expected a " + sdk::to_string(kind) + " plugin");
  }
  const Offer& offer = offers_[index];
  sdk::Plugin* object =
      guarded_call(info.name, context.instance, "create", [&] { return offer.entry->create(); });
  if (object == nullptr)
    throw PluginError("plugin '" + info.name +
                      "' could not be created (its factory returned null)");
  // Destroy the object if configuration fails, while its library is still loaded.
  struct Guard {
    sdk::Plugin* object;
    sdk::DestroyFn destroy;
    ~Guard() {
      if (object) destroy(object);
    }
  } guard{object, offer.entry->destroy};
  if (info.declares_parameters) {
    std::vector<std::string> names;
    for (const auto& p : info.parameters) names.push_back(p.name);
    context.params.declare(info.name, std::move(names));
  }
  guarded_call(info.name, context.instance, "configure", [&] { object->configure(context); });
  context.params.check_no_unknown_keys();
  guard.object = nullptr;
  return Created{object, offer.entry->destroy, offer.library};
}

}  // namespace vertisim::plugin

#pragma once
// PluginCatalog: finds, checks and loads plugin libraries with Boost.DLL, and creates plugin
// instances from them.
//
// A library is refused, with the reason recorded, when it cannot be loaded, lacks the manifest
// hook, was built for another SDK ABI version or with other struct sizes (checked before any
// other field is read), declares a malformed entry, or repeats a plugin name already known.
// Libraries open with RTLD_LOCAL | RTLD_NOW and stay loaded as long as the catalog or any
// instance created from them lives: a PluginInstance keeps its library alive.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "plugin/plugin_activity.hpp"
#include "plugin/search_path.hpp"
#include "vertisim/sdk/plugin.hpp"

namespace vertisim::plugin {

// One declared parameter (sdk::ParamSpec), copied out of the library.
struct ParamInfo {
  std::string name;
  sdk::ParamKind kind;
  std::string unit;      // quantity: the unit of a plain number; list/map: what it holds
  std::string fallback;  // the default as written, "" when required or none
  std::string range;     // as text; choice: the allowed words
  std::string doc;
};

struct PluginInfo {
  std::string name;
  sdk::PluginKind kind;
  std::string version;
  std::string summary;
  std::filesystem::path library;
  bool declares_parameters = false;  // the entry has a parameters() list
  std::vector<ParamInfo> parameters;
};

struct Refusal {
  std::filesystem::path library;
  std::string reason;
};

// A plugin failed while the host called it. what() names the plugin, where the scenario
// chose it, the operation and the plugin's own message.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs `body`, turning any exception into a PluginError (a ParamError keeps its location).
template <class Body>
decltype(auto) guarded_call(std::string_view plugin, std::string_view instance,
                            std::string_view operation, Body&& body);

class LoadedLibrary;

// Owns one plugin object: destroys it through its own library, then releases the library.
template <class Interface>
class PluginInstance {
 public:
  PluginInstance() = default;
  PluginInstance(Interface* object, sdk::DestroyFn destroy,
                 std::shared_ptr<const LoadedLibrary> library, std::string name,
                 std::string instance)
      : object_(object),
        destroy_(destroy),
        library_(std::move(library)),
        name_(std::move(name)),
        instance_(std::move(instance)) {}
  PluginInstance(PluginInstance&& other) noexcept { *this = std::move(other); }
  PluginInstance& operator=(PluginInstance&& other) noexcept {
    if (this != &other) {
      reset();
      object_ = std::exchange(other.object_, nullptr);
      destroy_ = std::exchange(other.destroy_, nullptr);
      library_ = std::move(other.library_);
      name_ = std::move(other.name_);
      instance_ = std::move(other.instance_);
    }
    return *this;
  }
  PluginInstance(const PluginInstance&) = delete;
  PluginInstance& operator=(const PluginInstance&) = delete;
  ~PluginInstance() { reset(); }

  Interface* get() const { return object_; }
  Interface* operator->() const { return object_; }
  Interface& operator*() const { return *object_; }
  explicit operator bool() const { return object_ != nullptr; }
  const std::string& name() const { return name_; }          // "wind.constant"
  const std::string& instance() const { return instance_; }  // "plugins.wind"

  // Calls a member of the plugin with exceptions turned into PluginError naming it.
  template <class Body>
  decltype(auto) call(std::string_view operation, Body&& body) const {
    return guarded_call(name_, instance_, operation,
                        [&]() -> decltype(auto) { return body(*object_); });
  }

  void reset() {
    if (object_ != nullptr) destroy_(object_);  // the library's own delete
    object_ = nullptr;
    library_.reset();  // only now may the library go
  }

 private:
  Interface* object_ = nullptr;
  sdk::DestroyFn destroy_ = nullptr;
  std::shared_ptr<const LoadedLibrary> library_;
  std::string name_;
  std::string instance_;
};

class PluginCatalog {
 public:
  PluginCatalog();
  ~PluginCatalog();
  PluginCatalog(PluginCatalog&&) noexcept;
  PluginCatalog& operator=(PluginCatalog&&) noexcept;

  // Loads every library (files named *.so) of each folder, folders in order, files by name.
  // A library whose file name was already loaded from an earlier folder is skipped (shadowed).
  void scan(const std::vector<SearchFolder>& folders);
  // Loads one library file. Returns false, and records why, when the library is refused.
  bool load_library(const std::filesystem::path& file);
  // With probing on, scan() first loads each library in a child process (fork, load, read the
  // manifest, exit): a library that crashes or ends the process while it loads (in a static
  // constructor or its manifest hook) or hangs for more than 10 s is refused with what
  // happened, instead of taking the host down. Costs a fork per library: `vertisim plugins`
  // and `validate` probe, runs do not.
  void set_probe_in_child(bool probe) { probe_ = probe; }

  const std::vector<PluginInfo>& plugins() const { return plugins_; }
  const std::vector<Refusal>& refusals() const { return refusals_; }
  const std::vector<std::filesystem::path>& shadowed() const { return shadowed_; }
  const std::vector<SearchFolder>& folders() const { return folders_; }
  const PluginInfo* find(std::string_view name) const;

  // Creates plugin `name` of the kind of Interface, configures it with `context` and rejects
  // parameters it did not read. Errors are sdk::ParamError located at `where` (unknown plugin,
  // wrong kind, unknown parameter) or PluginError (the plugin threw).
  template <class Interface>
  PluginInstance<Interface> create(std::string_view name, const sdk::PluginContext& context,
                                   const sdk::SourceMark& where = {}) const {
    const Created c = create_configured(name, Interface::kind, context, where);
    return PluginInstance<Interface>(static_cast<Interface*>(c.object), c.destroy, c.library,
                                     std::string(name), context.instance);
  }

 private:
  struct Created {
    sdk::Plugin* object;
    sdk::DestroyFn destroy;
    std::shared_ptr<const LoadedLibrary> library;
  };
  Created create_configured(std::string_view name, sdk::PluginKind kind,
                            const sdk::PluginContext& context, const sdk::SourceMark& where) const;
  void refuse(const std::filesystem::path& file, std::string reason);

  struct Offer {
    const sdk::PluginEntry* entry;
    std::shared_ptr<const LoadedLibrary> library;
  };
  std::vector<PluginInfo> plugins_;
  std::vector<Offer> offers_;  // parallel to plugins_
  std::vector<Refusal> refusals_;
  std::vector<std::filesystem::path> shadowed_;
  std::vector<SearchFolder> folders_;
  std::vector<std::string> loaded_file_names_;
  bool probe_ = false;
};

// ------------------------------------------------------------------ implementation details

[[noreturn]] void rethrow_as_plugin_error(std::string_view plugin, std::string_view instance,
                                          std::string_view operation);

template <class Body>
decltype(auto) guarded_call(std::string_view plugin, std::string_view instance,
                            std::string_view operation, Body&& body) {
  const PluginActivity activity(plugin, instance, operation);  // named if the plugin crashes
  try {
    return body();
  } catch (...) {
    rethrow_as_plugin_error(plugin, instance, operation);
  }
}

}  // namespace vertisim::plugin

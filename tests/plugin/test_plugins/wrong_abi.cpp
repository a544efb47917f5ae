// Claims a future SDK ABI version: the host must refuse it before reading further.
#include "vertisim/sdk/plugin.hpp"

extern "C" VERTISIM_SDK_EXPORT const vertisim::sdk::PluginManifest* vertisim_plugin_manifest() {
  static const vertisim::sdk::PluginManifest manifest{
      vertisim::sdk::kAbiVersion + 998, sizeof(vertisim::sdk::PluginManifest),
      sizeof(vertisim::sdk::PluginEntry), 0, nullptr};
  return &manifest;
}

// Right manifest, wrong entry size.
#include "vertisim/sdk/plugin.hpp"

extern "C" VERTISIM_SDK_EXPORT const vertisim::sdk::PluginManifest* vertisim_plugin_manifest() {
  static const vertisim::sdk::PluginManifest manifest{
      vertisim::sdk::kAbiVersion, sizeof(vertisim::sdk::PluginManifest),
      sizeof(vertisim::sdk::PluginEntry) - 8, 0, nullptr};
  return &manifest;
}

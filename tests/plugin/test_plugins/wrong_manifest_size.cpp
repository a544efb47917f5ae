// Right ABI number, wrong manifest size (as if built from a modified SDK header).
#include "vertisim/sdk/plugin.hpp"

extern "C" VERTISIM_SDK_EXPORT const vertisim::sdk::PluginManifest* vertisim_plugin_manifest() {
  static const vertisim::sdk::PluginManifest manifest{
      vertisim::sdk::kAbiVersion, sizeof(vertisim::sdk::PluginManifest) + 8,
      sizeof(vertisim::sdk::PluginEntry), 0, nullptr};
  return &manifest;
}

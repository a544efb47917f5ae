#pragma once
// The project templates of `vertisim new-plugin`, embedded at build time from
// core/app/templates/ (core/app/embed_templates.cmake).

#include <string_view>
#include <vector>

namespace vertisim::app {

struct TemplateFile {
  std::string_view path;  // relative to core/app/templates/, e.g. "dispatch/plugin.cpp"
  std::string_view text;  // with @NAME@, @CLASS@, ... placeholders
};

const std::vector<TemplateFile>& plugin_templates();

}  // namespace vertisim::app

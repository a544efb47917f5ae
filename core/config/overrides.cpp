#include "config/overrides.hpp"

#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "config/yaml_tree.hpp"

namespace vertisim::config {
namespace {

using sdk::ParamError;
using sdk::ParamNode;
using sdk::SourceMark;

constexpr std::string_view kLabel = "--set";

// Moves every mark on line 1 of the value `offset` columns to the right, so that it points into
// the whole assignment rather than into the value alone.
void shift_marks(ParamNode& node, int offset) {
  if (node.mark.line == 1) node.mark.column += offset;
  for (auto& item : node.items) shift_marks(item, offset);
  for (auto& e : node.entries) {
    if (e.key_mark.line == 1) e.key_mark.column += offset;
    shift_marks(e.value, offset);
  }
}

struct Component {
  std::string text;
  std::size_t offset;  // in the assignment
};

std::optional<std::size_t> as_index(const std::string& text) {
  std::size_t value = 0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || first == last) return std::nullopt;
  return value;
}

std::string join_path(const std::string& parent, const std::string& component) {
  return parent.empty() ? component : parent + "." + component;
}

}  // namespace

void apply_override(sdk::ParamNode& root, std::string_view assignment, std::string_view label) {
  const std::string hint =
      label == kLabel ? "in --set '" + std::string(assignment) + "'" : std::string();
  const auto at_column = [&](std::size_t offset) {
    return SourceMark{std::string(label), 1, static_cast<int>(offset) + 1};
  };
  // A key path that is not UTF-8 would make a tree with no YAML form (the value is checked by
  // parse_yaml).
  if (const std::size_t bad = first_invalid_utf8(assignment); bad != std::string_view::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(assignment[bad]));
    throw ParamError(at_column(bad), "", std::string("not valid UTF-8 (byte ") + byte + ")",
                     "the scenario's keys and values are UTF-8 text");
  }
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    throw ParamError(at_column(0), "", "expected key.path=value, found no '='", hint);
  }

  // Split the path, trimming blanks around it ("a.b = 1" is fine).
  std::size_t begin = 0;
  std::size_t end = equals;
  while (begin < end && assignment[begin] == ' ') ++begin;
  while (end > begin && assignment[end - 1] == ' ') --end;
  if (begin == end) throw ParamError(at_column(0), "", "empty key path before '='", hint);
  std::vector<Component> components;
  for (std::size_t start = begin;;) {
    const std::size_t dot = assignment.find('.', start);
    const std::size_t stop = dot == std::string_view::npos || dot > end ? end : dot;
    components.push_back(Component{std::string(assignment.substr(start, stop - start)), start});
    if (stop == end) break;
    start = stop + 1;
  }
  std::string path;
  for (const auto& c : components) {
    if (c.text.empty()) {
      throw ParamError(at_column(c.offset), path, "empty component in key path", hint);
    }
    path = join_path(path, c.text);
  }

  const std::size_t value_offset = equals + 1;
  ParamNode value;
  try {
    value = parse_yaml(assignment.substr(value_offset), std::string(label));
  } catch (const ParamError& e) {
    // Point into the whole assignment and name the key being set.
    SourceMark mark = e.mark();
    if (mark.line == 1) mark.column += static_cast<int>(value_offset);
    std::string where = path;
    if (!e.key_path().empty()) where = join_path(where, e.key_path());
    throw ParamError(mark, where, e.problem(),
                     e.hint().empty() || hint.empty() ? e.hint() + hint : e.hint() + "; " + hint);
  }
  shift_marks(value, static_cast<int>(value_offset));
  if (value.mark.line == 0) value.mark = at_column(value_offset);  // empty value: null

  ParamNode* node = &root;
  path.clear();
  for (std::size_t i = 0; i < components.size(); ++i) {
    const Component& c = components[i];
    const bool last = i + 1 == components.size();
    const std::string here = join_path(path, c.text);
    if (node->type == ParamNode::Type::null) {
      // Absent or `key:` with nothing: becomes a map.
      *node = ParamNode::make_map(at_column(c.offset));
    }
    if (node->type == ParamNode::Type::sequence) {
      const auto index = as_index(c.text);
      if (!index) {
        throw ParamError(at_column(c.offset), here,
                         "'" + c.text + "' indexes a list: expected a number 0.." +
                             std::to_string(node->items.size()),
                         hint);
      }
      if (*index > node->items.size() || (!last && *index == node->items.size())) {
        throw ParamError(at_column(c.offset), here,
                         "index " + c.text + " is out of range: the list has " +
                             std::to_string(node->items.size()) + " items",
                         hint);
      }
      if (*index == node->items.size()) {
        node->items.push_back(std::move(value));
        return;
      }
      node = &node->items[*index];
    } else if (node->type == ParamNode::Type::map) {
      ParamNode* child = node->find(c.text);
      if (child == nullptr) {
        node->entries.push_back(sdk::ParamEntry{c.text, ParamNode{}, at_column(c.offset)});
        child = &node->entries.back().value;
        child->mark = at_column(c.offset);
      }
      node = child;
    } else {
      throw ParamError(at_column(c.offset), here,
                       "cannot set a key inside " +
                           (path.empty() ? std::string("the document") : path) +
                           ", which is the scalar '" + node->scalar + "'",
                       hint);
    }
    path = here;
  }
  *node = std::move(value);
}

}  // namespace vertisim::config

#include "config/yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

namespace vertisim::config {
namespace {

using sdk::ParamEntry;
using sdk::ParamError;
using sdk::ParamNode;
using sdk::SourceMark;

std::string join_path(const std::string& parent, const std::string& component) {
  return parent.empty() ? component : parent + "." + component;
}

std::string at_line(const SourceMark& m) {
  return "line " + std::to_string(m.line) + ", column " + std::to_string(m.column);
}

// Builds a ParamNode tree from yaml-cpp's parser events, keeping a mark on every node and key.
class TreeBuilder final : public YAML::EventHandler {
 public:
  explicit TreeBuilder(const std::string& label) : label_(label) {
    root_.mark = SourceMark{label_, 0, 0};
  }

  SourceMark mark(const YAML::Mark& m) const {
    if (m.is_null()) return SourceMark{label_, 0, 0};
    return SourceMark{label_, m.line + 1, m.column + 1};
  }

  // The key path of the innermost map or list being read (for syntax errors). Not the key being
  // read: yaml-cpp scans ahead, so a syntax error may surface before that key's event.
  std::string error_path() const { return stack_.empty() ? std::string() : stack_.back().path; }

  ParamNode take_root() { return std::move(root_); }

  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents_ > 1) {
      throw ParamError(mark(m), "", "expected one YAML document, found a second one",
                       "remove the '---' separator and everything after it");
    }
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override {
    ParamNode n;
    n.mark = mark(m);
    complete(std::move(n), anchor, false);
  }

  void OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) {
      throw ParamError(mark(m), error_path(),
                       "alias refers to an anchor that is still being defined",
                       "an anchored node cannot contain an alias of itself");
    }
    complete(it->second, 0, false);
  }

  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    const bool merge_key = tag == "?" && value == "<<";
    complete(ParamNode::make_scalar(value, mark(m)), anchor, merge_key);
  }

  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    push(ParamNode::make_sequence(mark(m)), anchor);
  }
  void OnSequenceEnd() override { pop(); }

  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    push(ParamNode::make_map(mark(m)), anchor);
  }
  void OnMapEnd() override { pop(); }

 private:
  struct Frame {
    ParamNode node;  // the map or sequence being built
    YAML::anchor_t anchor = 0;
    std::string path;
    bool have_key = false;  // maps: a key was read, its value comes next
    ParamEntry key;         // that key and its mark
    bool key_is_merge = false;
    std::vector<ParamNode> merges;  // maps merged in with `<<`, in order
  };

  // The key path of the next node to complete inside the innermost frame.
  std::string child_path() const {
    const Frame& f = stack_.back();
    if (f.node.type == ParamNode::Type::sequence)
      return join_path(f.path, std::to_string(f.node.items.size()));
    return f.have_key ? join_path(f.path, f.key.key) : f.path;
  }

  void push(ParamNode node, YAML::anchor_t anchor) {
    std::string path = stack_.empty() ? std::string() : child_path();
    stack_.push_back(Frame{std::move(node), anchor, std::move(path), false, {}, false, {}});
  }

  void pop() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    for (ParamNode& merged : f.merges) {
      for (ParamEntry& e : merged.entries) {
        if (f.node.find(e.key) == nullptr) f.node.entries.push_back(std::move(e));
      }
    }
    complete(std::move(f.node), f.anchor, false);
  }

  void complete(ParamNode node, YAML::anchor_t anchor, bool merge_key) {
    if (anchor != 0) anchors_[anchor] = node;
    if (stack_.empty()) {
      root_ = std::move(node);
      return;
    }
    Frame& f = stack_.back();
    if (f.node.type == ParamNode::Type::sequence) {
      f.node.items.push_back(std::move(node));
      return;
    }
    if (!f.have_key) {
      if (node.type != ParamNode::Type::scalar) {
        throw ParamError(
            node.mark, f.path,
            std::string("map keys must be scalars, found ") + sdk::to_string(node.type));
      }
      f.key = ParamEntry{std::move(node.scalar), {}, node.mark};
      f.key_is_merge = merge_key;
      f.have_key = true;
      return;
    }
    f.have_key = false;
    if (f.key_is_merge) {
      add_merge(f, std::move(node));
      return;
    }
    if (const ParamEntry* first = find_entry(f.node, f.key.key)) {
      throw ParamError(
          f.key.key_mark, join_path(f.path, f.key.key), "duplicate key '" + f.key.key + "'",
          "first written at " + at_line(first->key_mark) + "; a key may appear only once in a map");
    }
    // `key:` with nothing after it: the parser marks the next token; point at the key instead.
    if (node.type == ParamNode::Type::null) node.mark = f.key.key_mark;
    f.node.entries.push_back(ParamEntry{std::move(f.key.key), std::move(node), f.key.key_mark});
  }

  static const ParamEntry* find_entry(const ParamNode& map, const std::string& key) {
    for (const auto& e : map.entries) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }

  void add_merge(Frame& f, ParamNode value) {
    const std::string path = join_path(f.path, "<<");
    if (value.type == ParamNode::Type::map) {
      f.merges.push_back(std::move(value));
      return;
    }
    if (value.type == ParamNode::Type::sequence) {
      for (ParamNode& item : value.items) {
        if (item.type != ParamNode::Type::map) {
          throw ParamError(item.mark, path, "a merge key '<<' takes a map or a list of maps");
        }
        f.merges.push_back(std::move(item));
      }
      return;
    }
    throw ParamError(value.mark, path, "a merge key '<<' takes a map or a list of maps");
  }

  std::string label_;
  ParamNode root_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, ParamNode> anchors_;
  int documents_ = 0;
};

// Short lists and maps of scalars read better in flow style: `position: {lat: 1, lon: 2}`.
bool fits_flow(const ParamNode& node) {
  std::size_t length = 0;
  auto scalar_ok = [&](const ParamNode& n) {
    if (n.type == ParamNode::Type::null) {
      length += 2;
      return true;
    }
    if (n.type != ParamNode::Type::scalar || n.scalar.find('\n') != std::string::npos) return false;
    length += n.scalar.size() + 2;
    return true;
  };
  if (node.type == ParamNode::Type::sequence) {
    for (const auto& item : node.items) {
      if (!scalar_ok(item)) return false;
    }
  } else {
    for (const auto& e : node.entries) {
      length += e.key.size() + 2;
      if (!scalar_ok(e.value)) return false;
    }
  }
  return length <= 72;
}

void emit(YAML::Emitter& out, const ParamNode& node) {
  switch (node.type) {
    case ParamNode::Type::null:
      out << YAML::Null;
      return;
    case ParamNode::Type::scalar:
      out << node.scalar;
      return;
    case ParamNode::Type::sequence:
      if (fits_flow(node)) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& item : node.items) emit(out, item);
      out << YAML::EndSeq;
      return;
    case ParamNode::Type::map:
      if (fits_flow(node)) out << YAML::Flow;
      out << YAML::BeginMap;
      for (const auto& e : node.entries) {
        out << YAML::Key << e.key << YAML::Value;
        emit(out, e.value);
      }
      out << YAML::EndMap;
      return;
  }
}

}  // namespace

sdk::ParamNode parse_yaml(std::string_view text, const std::string& file_label) {
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  TreeBuilder builder(file_label);
  try {
    while (parser.HandleNextDocument(builder)) {
    }
  } catch (const YAML::Exception& e) {
    throw ParamError(builder.mark(e.mark), builder.error_path(), "invalid YAML: " + e.msg);
  }
  return builder.take_root();
}

sdk::ParamNode load_yaml_file(const std::filesystem::path& file) {
  const std::string label = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) {
    const std::string reason = ec ? ec.message() : std::string("no such file");
    throw ParamError(SourceMark{label, 0, 0}, "", "cannot read file: " + reason);
  }
  if (std::filesystem::is_directory(status)) {
    throw ParamError(SourceMark{label, 0, 0}, "", "cannot read file: it is a directory",
                     "expected a YAML file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw ParamError(SourceMark{label, 0, 0}, "",
                     std::string("cannot read file: ") + std::strerror(errno));
  }
  // Read in chunks, at most kMaxYamlFileBytes, and stop at the first NUL byte: a device such as
  // /dev/zero or a binary file is refused after a few kilobytes, not read to exhaustion.
  std::string text;
  char chunk[1 << 16];
  int line = 1;
  std::size_t line_start = 0;  // offset in the file of the current line's first byte
  while (in) {
    in.read(chunk, sizeof chunk);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    const void* nul = std::memchr(chunk, '\0', got);
    const std::size_t scan =
        nul ? static_cast<std::size_t>(static_cast<const char*>(nul) - chunk) : got;
    for (std::size_t i = 0; i < scan; ++i)
      if (chunk[i] == '\n') {
        ++line;
        line_start = text.size() + i + 1;
      }
    if (nul != nullptr) {
      const auto column = static_cast<int>(text.size() + scan - line_start) + 1;
      throw ParamError(SourceMark{label, line, column}, "",
                       "cannot read file: it contains a NUL byte (a binary file or a device?)",
                       "expected a YAML text file");
    }
    if (text.size() + got > kMaxYamlFileBytes)
      throw ParamError(SourceMark{label, 0, 0}, "",
                       "cannot read file: it is larger than " +
                           std::to_string(kMaxYamlFileBytes >> 20) +
                           " MiB, the limit for a scenario or study file",
                       "expected a YAML file of a few kilobytes");
    text.append(chunk, got);
  }
  if (in.bad()) {
    throw ParamError(SourceMark{label, 0, 0}, "",
                     std::string("cannot read file: ") + std::strerror(errno));
  }
  return parse_yaml(text, label);
}

std::string to_yaml(const sdk::ParamNode& node) {
  YAML::Emitter out;
  out.SetIndent(2);
  emit(out, node);
  if (!out.good()) throw std::runtime_error("to_yaml: " + out.GetLastError());
  std::string text = out.c_str();
  if (!text.empty() && text.back() != '\n') text += '\n';
  return text;
}

}  // namespace vertisim::config

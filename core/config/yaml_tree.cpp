#include "config/yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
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

// The length of the UTF-8 character at s[i], or 0 if the bytes there are not one (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) -> unsigned {
    return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u;
  };
  const unsigned lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned low = 0x80;  // the range of the second byte; later ones are 0x80..0xbf
  unsigned high = 0xbf;
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) low = 0xa0;   // overlong
    if (lead == 0xed) high = 0x9f;  // surrogates
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) low = 0x90;   // overlong
    if (lead == 0xf4) high = 0x8f;  // above U+10FFFF
  } else {
    return 0;
  }
  for (std::size_t k = 1; k < length; ++k) {
    const unsigned b = byte(i + k);
    if (b < (k == 1 ? low : 0x80u) || b > (k == 1 ? high : 0xbfu)) return 0;
  }
  return length;
}

constexpr const char* kUtf8Hint =
    "YAML text is UTF-8 (convert a file saved as Latin-1 with iconv -f latin1 -t utf-8)";

std::string hex_byte(unsigned char b) {
  static constexpr char digits[] = "0123456789abcdef";
  return {'0', 'x', digits[b >> 4], digits[b & 0xf]};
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
    // parse_yaml() checked the text, but yaml-cpp decodes a UTF-16 or UTF-32 text (which it
    // detects from the first bytes) to UTF-8 without checking the code points.
    if (first_invalid_utf8(value) != std::string_view::npos) {
      throw ParamError(mark(m), stack_.empty() ? std::string() : child_path(),
                       "not valid UTF-8 (a code point outside Unicode)", kUtf8Hint);
    }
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

std::uint32_t code_point(std::string_view s, std::size_t i, std::size_t length) {
  static constexpr unsigned lead_mask[] = {0, 0x7f, 0x1f, 0x0f, 0x07};
  std::uint32_t cp = static_cast<unsigned char>(s[i]) & lead_mask[length];
  for (std::size_t k = 1; k < length; ++k)
    cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3f);
  return cp;
}

// Characters to_yaml writes as escapes: every control character (C0, DEL, C1: the parser would
// take some as line breaks or the end of the text, and none is visible), the byte order mark
// (dropped at the start of a text) and the Unicode line and paragraph separators.
bool escaped(std::uint32_t cp) {
  return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f) || cp == 0xfeff || cp == 0x2028 || cp == 0x2029;
}

bool has_escaped(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    if (escaped(code_point(s, i, n))) return true;
    i += n;
  }
  return false;
}

// Whether `s` can be written plain (unquoted) and read back as itself: yaml-cpp's emitter rules
// (IsValidPlainScalar), which to_yaml followed before it wrote YAML itself, so that the output of
// the shipped scenarios and study records stays byte for byte what it was.
bool plain_ok(std::string_view s, bool in_flow) {
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return false;
  const auto blank_or_break = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
  };
  const std::string_view never_first = in_flow ? "?,[]{}#&*!|>'\"%@`" : ",[]{}#&*!|>'\"%@`";
  const char first = s[0];
  if (blank_or_break(first) || never_first.find(first) != std::string_view::npos) return false;
  // `- x`, `? x`, `: x` (and `-x` in flow) start an entry, a key, a value rather than a scalar.
  const bool alone = s.size() == 1;
  if (in_flow ? (first == '-' || first == ':') && (alone || s[1] == ' ' || s[1] == '\t')
              : (first == '-' || first == '?' || first == ':') && (alone || blank_or_break(s[1])))
    return false;
  if (s.back() == ' ') return false;  // trailing blanks are trimmed
  if (has_escaped(s)) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool last = i + 1 == s.size();
    const char next = last ? '\0' : s[i + 1];
    if (c == '\t' || c == '\n') return false;
    if (c == ':' &&
        (last || blank_or_break(next) || (in_flow && (next == ',' || next == ']' || next == '}'))))
      return false;
    if (in_flow && std::string_view(",?[]{}").find(c) != std::string_view::npos) return false;
    if (blank_or_break(c) && next == '#') return false;  // a comment
  }
  return true;
}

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

bool on_one_line(const ParamNode& node) {
  return node.type == ParamNode::Type::null || node.type == ParamNode::Type::scalar ||
         fits_flow(node);
}

// Writes a tree as YAML text in the layout of yaml-cpp's emitter with an indent of 2 (what
// to_yaml used before), but with strings quoted and escaped by the project, for any content.
class Writer {
 public:
  std::string take() { return std::move(out_); }

  // `node` at `indent`; `inline_start`: its first line continues the current line (after "- ",
  // "? " or ": ").
  void block(const ParamNode& node, std::size_t indent, bool inline_start,
             const std::string& path) {
    if (on_one_line(node)) {
      one_line(node, indent == 0 && !inline_start ? Place::line_start : Place::block, path);
    } else if (node.type == ParamNode::Type::sequence) {
      for (std::size_t i = 0; i < node.items.size(); ++i) {
        if (i > 0 || !inline_start) new_line(indent);
        out_ += '-';
        const ParamNode& item = node.items[i];
        const std::string item_path = join_path(path, std::to_string(i));
        if (item.type == ParamNode::Type::sequence && !on_one_line(item)) {
          block(item, indent + 2, false, item_path);
        } else {
          out_ += ' ';
          block(item, indent + 2, true, item_path);
        }
      }
    } else {
      for (std::size_t i = 0; i < node.entries.size(); ++i) {
        if (i > 0 || !inline_start) new_line(indent);
        const ParamEntry& e = node.entries[i];
        const Place place = indent == 0 ? Place::line_start : Place::block;
        const std::string key = text(e.key, place, e.key_mark, path, true);
        // yaml-cpp's parser reads a key on the line of its value only up to 1024 bytes (YAML's
        // limit for implicit keys); past that the key gets a line of its own after "? ".
        const bool long_key = key.size() > 1024;
        if (long_key) {
          out_ += "? ";
          out_ += text(e.key, Place::block, e.key_mark, path, true);
          new_line(indent);
        } else {
          out_ += key;
        }
        out_ += ':';
        const std::string value_path = join_path(path, e.key);
        if (on_one_line(e.value) || long_key) {
          out_ += ' ';
          block(e.value, indent + 2, true, value_path);
        } else {
          block(e.value, indent + 2, false, value_path);
        }
      }
    }
  }

 private:
  // Where a string is written: in a block, at the start of a line (column 1, where "---" and
  // "..." mark documents), or in a flow list or map (where ",[]{}" end it).
  enum class Place { block, line_start, flow };

  void new_line(std::size_t indent) {
    if (!out_.empty()) out_ += '\n';
    out_.append(indent, ' ');
  }

  void one_line(const ParamNode& node, Place place, const std::string& path) {
    switch (node.type) {
      case ParamNode::Type::null: out_ += '~'; return;
      case ParamNode::Type::scalar:
        out_ += text(node.scalar, place, node.mark, path, false);
        return;
      case ParamNode::Type::sequence:
        out_ += '[';
        for (std::size_t i = 0; i < node.items.size(); ++i) {
          if (i > 0) out_ += ", ";
          one_line(node.items[i], Place::flow, join_path(path, std::to_string(i)));
        }
        out_ += ']';
        return;
      case ParamNode::Type::map:
        out_ += '{';
        for (std::size_t i = 0; i < node.entries.size(); ++i) {
          const ParamEntry& e = node.entries[i];
          if (i > 0) out_ += ", ";
          out_ += text(e.key, Place::flow, e.key_mark, path, true);
          out_ += ": ";
          one_line(e.value, Place::flow, join_path(path, e.key));
        }
        out_ += '}';
        return;
    }
  }

  // A key or scalar: plain when that reads back as the same text, else double-quoted. Bytes that
  // are not UTF-8 have no YAML form (an escape such as "\xe9" reads back as U+00E9, two bytes).
  static std::string text(std::string_view s, Place place, const SourceMark& mark,
                          const std::string& path, bool is_key) {
    if (const std::size_t bad = first_invalid_utf8(s); bad != std::string_view::npos) {
      throw ParamError(mark, path,
                       std::string(is_key ? "a key" : "the value") + " is not valid UTF-8 (byte " +
                           hex_byte(static_cast<unsigned char>(s[bad])) + " at offset " +
                           std::to_string(bad) + "), so it cannot be written as YAML");
    }
    const bool marker = place == Place::line_start && s.size() >= 3 &&
                        (s.substr(0, 3) == "---" || s.substr(0, 3) == "...") &&
                        (s.size() == 3 ? !is_key : s[3] == ' ');  // a key is followed by ':'
    const bool merge = is_key && s == "<<";                       // plain, the YAML 1.1 merge key
    if (!marker && !merge && plain_ok(s, place == Place::flow)) return std::string(s);
    std::string out = "\"";
    for (std::size_t i = 0; i < s.size();) {
      const std::size_t n = utf8_length(s, i);
      const std::uint32_t cp = code_point(s, i, n);
      switch (cp) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\0': out += "\\0"; break;
        case '\a': out += "\\a"; break;
        case '\b': out += "\\b"; break;
        case '\t': out += "\\t"; break;
        case '\n': out += "\\n"; break;
        case '\v': out += "\\v"; break;
        case '\f': out += "\\f"; break;
        case '\r': out += "\\r"; break;
        case 0x1b: out += "\\e"; break;
        default:
          if (escaped(cp)) {
            static constexpr char digits[] = "0123456789abcdef";
            out += cp <= 0xff ? "\\x" : "\\u";
            for (int shift = cp <= 0xff ? 4 : 12; shift >= 0; shift -= 4)
              out += digits[(cp >> shift) & 0xf];
          } else {
            out.append(s, i, n);
          }
      }
      i += n;
    }
    out += '"';
    return out;
  }

  std::string out_;
};

}  // namespace

sdk::ParamNode parse_yaml(std::string_view text, const std::string& file_label) {
  // A tree holds UTF-8 only: to_yaml() could not write other bytes back (see Writer::text).
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string_view::npos) {
    const std::size_t line_start = text.rfind('\n', bad) + 1;  // npos + 1 == 0 on line 1
    const auto line = static_cast<int>(std::count(text.begin(), text.begin() + bad, '\n')) + 1;
    throw ParamError(
        SourceMark{file_label, line, static_cast<int>(bad - line_start) + 1}, "",
        "not valid UTF-8 (byte " + hex_byte(static_cast<unsigned char>(text[bad])) + ")",
        kUtf8Hint);
  }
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
  Writer writer;
  writer.block(node, 0, false, "");
  std::string text = writer.take();
  text += '\n';
  return text;
}

std::size_t first_invalid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

}  // namespace vertisim::config

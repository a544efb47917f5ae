#pragma once
// YAML text <-> sdk::ParamNode, the plain-data tree the rest of the host (and, through
// sdk::Params, every plugin) reads. yaml-cpp stays behind this header.
//
// Parsing rules:
// - Scalars are kept as the text written (quotes removed, escapes resolved); a plain `~`, `null`
//   or an empty value becomes a null node. Tags are ignored.
// - Every node and every map key carries a 1-based SourceMark{file_label, line, column}; a null
//   value written as `key:` carries the mark of its key.
// - Map keys must be scalars and unique within their map (a duplicate is an error at the second
//   occurrence). Map entries keep file order.
// - Anchors and aliases are resolved into copies; the YAML 1.1 merge key (`<<: *base`, or a list
//   of aliases) copies the entries of the merged maps that the map does not set itself.
// - Only one document per text; an empty text is a null node.
// - The text must be UTF-8 (the only bytes to_yaml can write back): other bytes are an error at
//   their line and column, "<file>:<line>:<col>: not valid UTF-8 (byte 0xe9); <hint>".
// - Syntax errors are sdk::ParamError "<file>:<line>:<col>: <key.path>: invalid YAML: <message>",
//   the key path being where the parser was when it failed.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "vertisim/sdk/params.hpp"

namespace vertisim::config {

// Parses one YAML document. `file_label` goes into every SourceMark ("scenarios/a.yaml", "--set").
sdk::ParamNode parse_yaml(std::string_view text, const std::string& file_label);

// The largest scenario or study file load_yaml_file() reads (16 MiB; the shipped ones are a few
// kilobytes).
inline constexpr std::size_t kMaxYamlFileBytes = std::size_t{16} << 20;

// Reads and parses `file`; the label of the marks is `file` as given. A missing or unreadable
// file, one larger than kMaxYamlFileBytes or one holding a NUL byte (a binary file, a device
// such as /dev/zero) is a ParamError naming the file and the reason; reading stops at the
// first NUL or past the limit.
sdk::ParamNode load_yaml_file(const std::filesystem::path& file);

// Emits `node` as block-style YAML (short lists and maps of scalars in flow style), in yaml-cpp's
// emitter layout with an indent of 2. Parsing the result gives back the same tree (marks aside),
// and emitting that again gives the same text: strings that would read otherwise are
// double-quoted, control characters (and NEL, BOM, U+2028/9) written as escapes ("\r", "\x01").
// A key or scalar that is not valid UTF-8 (parse_yaml gives none; a tree built or changed in
// code may hold one, e.g. a --set key path) has no YAML form: a ParamError at its mark.
std::string to_yaml(const sdk::ParamNode& node);

// The offset of the first byte of `text` that is not part of valid UTF-8 (RFC 3629), or npos.
std::size_t first_invalid_utf8(std::string_view text);

}  // namespace vertisim::config

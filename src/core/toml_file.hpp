#pragma once
// The one way TOML inputs are read (scene configs, sweep files, check tolerances, panel
// grids): size-capped, syntax errors as "<source>:<line>: <what>", values quoted short.

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace mg {

// The most dotted parts a key or a table header may have ("a.b.c" has 3); real ones have
// at most 4.
inline constexpr int kMaxTomlKeyParts = 100;

// Parses `text`; `source` names it in messages. Throws InputError on a syntax error, and on
// a key or table header of more than kMaxTomlKeyParts parts (naming its line).
toml::table parse_toml(std::string_view text, const std::string& source);
// Parses `text` (a value given as "v = VALUE"), or nullopt on a syntax error or a key of
// too many parts: for a value that may also be meant as a bare word.
std::optional<toml::table> try_parse_toml(std::string_view text);
// Reads (read_text_file, kMaxTomlBytes) and parses a TOML file; `what` names its kind.
toml::table load_toml_file(const std::filesystem::path& path, std::string_view what);

// "<source>:<line>" of a node, or `source` when the node has no position (a --set value).
std::string toml_at(const std::string& source, const toml::node& n);

// A value as the user wrote it, for messages: strings quoted, anything long shortened.
std::string toml_value_text(const toml::node& n);

// `s` as a TOML string literal, quotes and backslashes escaped.
std::string toml_quoted(std::string_view s);

}  // namespace mg

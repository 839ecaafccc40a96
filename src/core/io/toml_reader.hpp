// Typed, checked access to the tables of a scenario document. Every failure
// throws InputError naming where (FILE:LINE, or the --set argument), the
// dotted key, the value and the rule broken.
#pragma once

#include <toml++/toml.h>

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/model/types.hpp"
#include "core/util/number_text.hpp"

namespace mm::scenario_io {

// A whole scenario file: its text checked and made ASCII for the parser
// (toml_text_check.hpp), then parsed. Throws InputError naming the source,
// the line and the syntax error.
toml::table parse_document(std::string_view text, const std::string& source);
// The whole of a scenario file; throws InputError naming it if it cannot be read.
std::string read_text_file(const std::string& path);

// Overrides are parsed with a source path that starts with this, so every
// node they put in the document says which --set argument it came from.
inline constexpr std::string_view kOverrideSourcePrefix = "--set ";

// "FILE:LINE" for a node read from a file, "--set K=V" for one set by an
// override, fallback when the node is null or has no source.
std::string node_location(const toml::node* node, const std::string& fallback);

// Numbers in messages: mm::number_text (core/util/number_text.hpp).
using ::mm::number_text;
// A node's value as TOML-like text (5, "five", [1, 2]); empty for tables.
std::string value_text(const toml::node& node);

// Throws "LOC: key 'KEY' = VALUE: RULE" (without " = VALUE" for tables).
[[noreturn]] void fail_at(const toml::node& node, const std::string& key, const std::string& fallback,
                          std::string_view rule);

// A finite number (integers accepted), else fail_at.
double to_number(const toml::node& node, const std::string& key, const std::string& fallback);
// [x, y]: an array of two finite numbers.
Vec2 to_vec2(const toml::node& node, const std::string& key, const std::string& fallback);

class TableReader {
 public:
  // path: dotted key of the table, "" for the document root.
  TableReader(const toml::table& table, std::string path, std::string source);

  const std::string& source() const { return source_; }
  std::string key_path(std::string_view key) const;
  const toml::node* get(std::string_view key) const { return table_->get(key); }
  bool has(std::string_view key) const { return get(key) != nullptr; }

  // Rejects the first key not in known, suggesting the closest one. what
  // names the kind of table for the message ("a polyline path"), may be empty.
  void check_keys(std::span<const std::string_view> known, std::string_view what = {}) const;

  // Numbers are finite; "required" ones fail when absent, with what saying
  // what the key is for.
  std::optional<double> optional_number(std::string_view key) const;
  double number(std::string_view key, double fallback) const;
  double required_number(std::string_view key, std::string_view what) const;
  // As number() / required_number(), and the value must be > 0.
  double positive(std::string_view key, double fallback) const;
  double required_positive(std::string_view key, std::string_view what) const;

  bool boolean(std::string_view key, bool fallback) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  std::string required_string(std::string_view key, std::string_view what) const;
  const toml::array* optional_array(std::string_view key) const;
  const toml::array& required_array(std::string_view key, std::string_view what) const;

  // The sub-table at key, nullopt when absent.
  std::optional<TableReader> child(std::string_view key) const;
  // The sub-table at key, or an empty one when absent so that defaults apply.
  TableReader child_or_empty(std::string_view key) const;

  // Throws "LOC: key 'K' = V: rule" at the node of key; for an absent key
  // (a default broke the rule), "LOC: key 'K': not given, ...: rule".
  [[noreturn]] void fail_value(std::string_view key, std::string_view rule) const;
  // Throws "LOC: key 'K': rule" at this table: for absent keys.
  [[noreturn]] void fail_key(std::string_view key, std::string_view rule) const;

 private:
  std::string location() const;
  double check_positive(std::string_view key, double value) const;

  const toml::table* table_;
  std::string path_;
  std::string source_;
};

}  // namespace mm::scenario_io

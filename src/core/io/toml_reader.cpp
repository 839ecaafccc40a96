#include "core/io/toml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/io/closest_key.hpp"
#include "core/util/input_error.hpp"
#include "core/io/toml_text_check.hpp"
#include "core/util/number_text.hpp"

namespace mm::scenario_io {

namespace {

constexpr std::size_t kMaxValueText = 60;  // longer values are cut: the key says which

std::string quoted(std::string_view s) {
  std::string text(1, '\'');  // appended, not "'" + s + "'": GCC 12 warns about that falsely
  return text.append(s).append(1, '\'');
}

[[noreturn]] void fail(const std::string& key, const std::string& location, std::string_view message) {
  throw InputError(key, location + ": " + std::string(message));
}

std::string array_text(const toml::array& array) {
  std::string text = "[";
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string element = value_text(*array.get(i));
    if (element.empty()) return {};  // an array of tables: not worth printing
    text += (i > 0 ? ", " : "") + element;
    if (text.size() > kMaxValueText) return text + ", ...]";
  }
  return text + "]";
}

// Tables that an override created on its way to a key have no source of
// their own; what is inside them says where they came from.
const toml::node* with_source(const toml::node* node) {
  if (node == nullptr || node->source().path) return node;
  if (const toml::table* table = node->as_table()) {
    for (const auto& [key, child] : *table) {
      if (const toml::node* found = with_source(&child)) return found;
    }
  }
  return nullptr;
}

}  // namespace

toml::table parse_document(std::string_view text, const std::string& source) {
  const std::string ascii = check_toml_text(text, source);
  try {
    return toml::parse(ascii, std::string_view(source));
  } catch (const toml::parse_error& e) {
    throw InputError("", source + ":" + std::to_string(e.source().begin.line) +
                             ": TOML syntax error: " + std::string(e.description()));
  }
}

std::string node_location(const toml::node* node, const std::string& fallback) {
  node = with_source(node);
  if (node == nullptr) return fallback;
  const std::string& path = *node->source().path;
  if (path.starts_with(kOverrideSourcePrefix)) return path;
  return path + ":" + std::to_string(node->source().begin.line);
}

std::string value_text(const toml::node& node) {
  if (const auto* s = node.as_string()) return "\"" + s->get() + "\"";
  if (const auto* d = node.as_floating_point()) return number_text(d->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) return array_text(*a);
  if (node.is_table()) return {};
  std::ostringstream os;  // dates and times
  node.visit([&os](const auto& v) { os << v; });
  return os.str();
}

void fail_at(const toml::node& node, const std::string& key, const std::string& fallback, std::string_view rule) {
  const std::string value = value_text(node);
  const std::string shown = value.empty() ? "" : " = " + value;
  fail(key, node_location(&node, fallback), "key " + quoted(key) + shown + ": " + std::string(rule));
}

double to_number(const toml::node& node, const std::string& key, const std::string& fallback) {
  double v = 0.0;
  if (const auto* d = node.as_floating_point()) {
    v = d->get();
  } else if (const auto* i = node.as_integer()) {
    v = static_cast<double>(i->get());
  } else {
    fail_at(node, key, fallback, "expected a number");
  }
  // TOML allows nan and inf; no parameter of a scenario means anything with them.
  if (!std::isfinite(v)) fail_at(node, key, fallback, "must be a finite number");
  return v;
}

Vec2 to_vec2(const toml::node& node, const std::string& key, const std::string& fallback) {
  const toml::array* a = node.as_array();
  if (a == nullptr || a->size() != 2) fail_at(node, key, fallback, "expected [x, y]");
  return {to_number(*a->get(0), key + ".0", fallback), to_number(*a->get(1), key + ".1", fallback)};
}

TableReader::TableReader(const toml::table& table, std::string path, std::string source)
    : table_(&table), path_(std::move(path)), source_(std::move(source)) {}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string TableReader::location() const {
  // Problems with the document as a whole are reported against the source.
  return path_.empty() ? source_ : node_location(table_, source_);
}

void TableReader::check_keys(std::span<const std::string_view> known, std::string_view what) const {
  for (const auto& [key, node] : *table_) {
    const std::string_view name = key.str();
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    std::string message = "unknown key " + quoted(key_path(name));
    if (!what.empty()) message += " for " + std::string(what);
    if (const auto suggestion = closest_key(name, known)) {
      message += "; did you mean " + quoted(*suggestion) + "?";
    }
    fail(key_path(name), node_location(&node, source_), message);
  }
}

std::optional<double> TableReader::optional_number(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  return to_number(*node, key_path(key), source_);
}

double TableReader::number(std::string_view key, double fallback) const {
  return optional_number(key).value_or(fallback);
}

double TableReader::required_number(std::string_view key, std::string_view what) const {
  const std::optional<double> v = optional_number(key);
  if (!v) fail_key(key, "missing; required: " + std::string(what));
  return *v;
}

double TableReader::check_positive(std::string_view key, double value) const {
  if (value > 0.0) return value;
  if (has(key)) fail_value(key, "must be > 0");
  fail_key(key, "the default " + number_text(value) + " must be > 0");
}

double TableReader::positive(std::string_view key, double fallback) const {
  return check_positive(key, number(key, fallback));
}

double TableReader::required_positive(std::string_view key, std::string_view what) const {
  return check_positive(key, required_number(key, what));
}

bool TableReader::boolean(std::string_view key, bool fallback) const {
  const toml::node* node = get(key);
  if (node == nullptr) return fallback;
  if (const auto* b = node->as_boolean()) return b->get();
  fail_value(key, "expected true or false");
}

std::optional<std::string> TableReader::optional_string(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (const auto* s = node->as_string()) return s->get();
  fail_value(key, "expected a string");
}

std::string TableReader::required_string(std::string_view key, std::string_view what) const {
  std::optional<std::string> s = optional_string(key);
  if (!s) fail_key(key, "missing; required: " + std::string(what));
  return *s;
}

const toml::array* TableReader::optional_array(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return nullptr;
  if (const auto* a = node->as_array()) return a;
  fail_value(key, "expected an array");
}

const toml::array& TableReader::required_array(std::string_view key, std::string_view what) const {
  const toml::array* a = optional_array(key);
  if (a == nullptr) fail_key(key, "missing; required: " + std::string(what));
  return *a;
}

std::optional<TableReader> TableReader::child(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (const auto* t = node->as_table()) return TableReader(*t, key_path(key), source_);
  fail_value(key, "expected a table [" + key_path(key) + "]");
}

TableReader TableReader::child_or_empty(std::string_view key) const {
  static const toml::table kEmpty;
  std::optional<TableReader> c = child(key);
  return c ? *c : TableReader(kEmpty, key_path(key), source_);
}

void TableReader::fail_value(std::string_view key, std::string_view rule) const {
  // A rule can fail on a default too (push.target_speed against a small
  // controller.v_e_max): there is no node to point at, so say it was not given.
  const toml::node* node = get(key);
  if (node == nullptr) fail_key(key, "not given, so its default is in force: " + std::string(rule));
  fail_at(*node, key_path(key), source_, rule);
}

void TableReader::fail_key(std::string_view key, std::string_view rule) const {
  fail(key_path(key), location(), "key " + quoted(key_path(key)) + ": " + std::string(rule));
}

}  // namespace mm::scenario_io

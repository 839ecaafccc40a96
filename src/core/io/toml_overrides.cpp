#include "core/io/toml_overrides.hpp"

#include <algorithm>
#include <cctype>

#include "core/util/input_error.hpp"
#include "core/io/toml_path.hpp"
#include "core/io/toml_reader.hpp"
#include "core/io/toml_text_check.hpp"

namespace mm {

namespace {

std::string_view trim(std::string_view s) {
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

Override parse_override(std::string_view arg) {
  const std::size_t eq = arg.find('=');
  const std::string_view key = trim(arg.substr(0, eq));
  const std::string_view value = eq == std::string_view::npos ? "" : trim(arg.substr(eq + 1));
  if (eq == std::string_view::npos || key.empty() || value.empty()) {
    throw InputError(std::string(key), "--set " + std::string(arg) + ": expected KEY=VALUE, e.g. controller.rho=6");
  }
  return {std::string(key), std::string(value)};
}

}  // namespace mm

namespace mm::scenario_io {

namespace {

struct Target {
  std::string label;  // "--set KEY=VALUE", for messages and as the nodes' source
  std::string key;
};

[[noreturn]] void fail(const Target& t, std::string_view message) {
  throw InputError(t.key, t.label + ": " + std::string(message));
}

bool is_bare_word(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalpha(c) != 0 || c == '_'; });
}

// The value text as a TOML node, parsed as the document "v = VALUE" so that it
// follows TOML's rules exactly and remembers the --set argument as its source.
toml::table parse_value(const Target& t, const std::string& value) {
  try {
    // The text exactly as the parser gets it, made ASCII (see there).
    const ParserText text = to_parser_text("v = " + value);
    if (const std::optional<UnsafeChar>& c = text.unsafe) {
      fail(t, "character " + c->what + " " + c->rule + "; a text value needs quotes, e.g. \"text\"");
    }
    toml::table parsed = toml::parse(text.text, std::string(t.label));
    if (parsed.size() != 1 || !parsed.contains("v")) fail(t, "the value must be one TOML value");
    return parsed;
  } catch (const toml::parse_error& e) {
    // A bare word such as circle is almost surely meant as the string "circle".
    if (is_bare_word(value)) return parse_value(t, "\"" + value + "\"");
    fail(t, "not a TOML value (" + std::string(e.description()) + ")");
  }
}

// The index component names in the array at walked, checked: the joints
// count from 1 (joints.1 is q1's), every other array from 0.
void check_index(const Target& t, const std::string& walked, const std::string& component,
                 const std::optional<std::size_t>& index, std::size_t size) {
  const bool from_one = counts_from_one(walked);
  const std::string range =
      size == 0 ? std::string("none")
                : walked + "." + element_key(walked, 0) + " to " + walked + "." + element_key(walked, size - 1);
  if (from_one && component == "0") {
    fail(t, "'" + walked + ".0' names no joint: joints count from 1, as q1 .. qn do; the first joint is '" + walked +
                ".1' (" + std::to_string(size) + " joints: " + range + ")");
  }
  if (!index) fail(t, "'" + walked + "' is an array: expected an index, not '" + component + "'");
  if (*index >= size) {
    fail(t, "index " + component + " is out of range: '" + walked + "' has " + std::to_string(size) + " entries (" +
                range + ")");
  }
}

// One step down from node (at dotted path walked) to component, creating a
// table when it is missing.
toml::node& descend(const Target& t, toml::node& node, const std::string& component, const std::string& walked) {
  if (toml::array* array = node.as_array()) {
    const std::optional<std::size_t> index = element_index(walked, component);
    check_index(t, walked, component, index, array->size());
    return *array->get(*index);
  }
  toml::table* table = node.as_table();
  if (table == nullptr) fail(t, "'" + walked + "' is a value, not a table");
  if (!table->contains(component)) table->insert(component, toml::table{});
  return *table->get(component);
}

void put_leaf(const Target& t, toml::node& parent, const std::string& leaf, const std::string& walked,
              toml::node&& value) {
  if (toml::array* array = parent.as_array()) {
    const std::optional<std::size_t> index = element_index(walked, leaf);
    check_index(t, walked, leaf, index, array->size());
    array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(*index), std::move(value));
    return;
  }
  toml::table* table = parent.as_table();
  if (table == nullptr) fail(t, "'" + walked + "' is a value, not a table");
  table->insert_or_assign(leaf, std::move(value));
}

void apply_one(toml::table& doc, const Override& o) {
  const Target t{std::string(kOverrideSourcePrefix) + o.key + "=" + o.value, o.key};
  const std::vector<std::string> parts = split_key(o.key);
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
    fail(t, "empty component in key '" + o.key + "'");
  }
  toml::table parsed = parse_value(t, o.value);

  toml::node* node = &doc;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    node = &descend(t, *node, parts[i], walked);
    walked += (i > 0 ? "." : "") + parts[i];
  }
  put_leaf(t, *node, parts.back(), walked, std::move(*parsed.get("v")));
}

}  // namespace

void apply_overrides(toml::table& doc, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) apply_one(doc, o);
}

}  // namespace mm::scenario_io

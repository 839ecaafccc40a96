#include "core/io/toml_path.hpp"

#include <algorithm>
#include <cctype>

namespace mm::scenario_io {

std::vector<std::string> split_key(std::string_view dotted) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    parts.emplace_back(dotted.substr(start, dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

std::optional<std::size_t> parse_index(std::string_view component) {
  if (component.empty() || component.size() > 9) return std::nullopt;
  const bool digits =
      std::all_of(component.begin(), component.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  if (!digits) return std::nullopt;
  return static_cast<std::size_t>(std::stoul(std::string(component)));
}

bool counts_from_one(std::string_view array_path) {
  const std::size_t dot = array_path.rfind('.');
  const std::string_view last = array_path.substr(dot == std::string_view::npos ? 0 : dot + 1);
  // controller.u_q_max, as an array, holds one rate per joint: q1's first.
  return last == "joints" || last == "u_q_max";
}

std::optional<std::size_t> element_index(std::string_view array_path, std::string_view component) {
  const std::optional<std::size_t> index = parse_index(component);
  if (!index || !counts_from_one(array_path)) return index;
  if (*index == 0) return std::nullopt;
  return *index - 1;
}

std::string element_key(std::string_view array_path, std::size_t i) {
  return std::to_string(counts_from_one(array_path) ? i + 1 : i);
}

// One step down from node (at dotted path walked): a table by key, an array
// by index.
static const toml::node* child(const toml::node& node, std::string_view walked, std::string_view component) {
  if (const toml::table* table = node.as_table()) return table->get(component);
  if (const toml::array* array = node.as_array()) {
    const std::optional<std::size_t> index = element_index(walked, component);
    return index ? array->get(*index) : nullptr;
  }
  return nullptr;
}

const toml::node* find_nearest(const toml::table& root, std::string_view dotted) {
  const toml::node* found = nullptr;
  const toml::node* node = &root;
  std::string walked;
  for (const std::string& component : split_key(dotted)) {
    node = child(*node, walked, component);
    if (node == nullptr) break;
    found = node;
    walked += (walked.empty() ? "" : ".") + component;
  }
  return found;
}

const toml::node* find_exact(const toml::table& root, std::string_view dotted) {
  const toml::node* node = &root;
  std::string walked;
  for (const std::string& component : split_key(dotted)) {
    node = child(*node, walked, component);
    if (node == nullptr) return nullptr;
    walked += (walked.empty() ? "" : ".") + component;
  }
  return node;
}

}  // namespace mm::scenario_io

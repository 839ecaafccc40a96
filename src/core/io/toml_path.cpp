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

// One step down from node: a table by key, an array by index.
static const toml::node* child(const toml::node& node, std::string_view component) {
  if (const toml::table* table = node.as_table()) return table->get(component);
  if (const toml::array* array = node.as_array()) {
    const std::optional<std::size_t> index = parse_index(component);
    return index ? array->get(*index) : nullptr;
  }
  return nullptr;
}

const toml::node* find_nearest(const toml::table& root, std::string_view dotted) {
  const toml::node* found = nullptr;
  const toml::node* node = &root;
  for (const std::string& component : split_key(dotted)) {
    node = child(*node, component);
    if (node == nullptr) break;
    found = node;
  }
  return found;
}

const toml::node* find_exact(const toml::table& root, std::string_view dotted) {
  const toml::node* node = &root;
  for (const std::string& component : split_key(dotted)) {
    node = child(*node, component);
    if (node == nullptr) return nullptr;
  }
  return node;
}

}  // namespace mm::scenario_io

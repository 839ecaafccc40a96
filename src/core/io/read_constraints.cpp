#include <array>
#include <string>
#include <string_view>

#include "core/io/scenario_keys.hpp"
#include "core/io/sections.hpp"

namespace mm::scenario_io {

namespace {

// Row i of A: n finite numbers, not all zero (a zero row constrains nothing
// and has no distance to its hyperplane), and 0 for q1, which wraps around.
void read_row(const toml::node& node, int i, int n, const std::string& key_a, const std::string& source, ConsMat& A) {
  const std::string key = key_a + "." + std::to_string(i);
  const toml::array* row = node.as_array();
  if (row == nullptr) {
    fail_at(node, key, source, "expected an array of n = " + std::to_string(n) + " numbers");
  }
  if (static_cast<int>(row->size()) != n) {
    fail_at(node, key, source,
            "has " + std::to_string(row->size()) + " entries, expected one per joint (n = " + std::to_string(n) + ")");
  }
  for (int j = 0; j < n; ++j) {
    A(i, j) = to_number(*row->get(static_cast<std::size_t>(j)), key + "." + std::to_string(j), source);
  }
  if (A(i, 0) != 0.0) fail_at(*row->get(0), key + ".0", source, "must be 0: q1 is unconstrained");
  if (A.row(i).norm() == 0.0) {
    fail_at(node, key, source, "a constraint row must have a non-zero norm");
  }
}

}  // namespace

void read_constraints(const TableReader& root, Scenario& out) {
  const int n = out.robot.n;
  out.robot.A.resize(0, n);
  out.robot.b.resize(0);
  const std::optional<TableReader> c = root.child("constraints");
  if (!c) return;
  c->check_keys(section_keys("constraints"));

  const toml::array& a = c->required_array("A", "rows of A in A q <= b");
  const toml::array& b = c->required_array("b", "right-hand sides of A q <= b");
  const int k = static_cast<int>(a.size());
  if (k > kMaxConstraints) {
    c->fail_value("A",
                  std::to_string(k) + " rows given, at most " + std::to_string(kMaxConstraints) + " are supported");
  }
  if (static_cast<int>(b.size()) != k) {
    c->fail_value(
        "b", "has " + std::to_string(b.size()) + " entries, expected one per row of A (" + std::to_string(k) + ")");
  }

  out.robot.A.resize(k, n);
  out.robot.b.resize(k);
  for (int i = 0; i < k; ++i) {
    read_row(*a.get(static_cast<std::size_t>(i)), i, n, c->key_path("A"), c->source(), out.robot.A);
    out.robot.b[i] =
        to_number(*b.get(static_cast<std::size_t>(i)), c->key_path("b") + "." + std::to_string(i), c->source());
  }
}

}  // namespace mm::scenario_io

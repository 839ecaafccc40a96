#include "app/edit_history.hpp"

#include <algorithm>
#include <cstdio>

#include "core/spec/param_table.hpp"
#include "scene/notation.hpp"

namespace mm::app {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string joint_name(int i) {
  std::string out = "q";  // appended: GCC 12 warns (-Wrestrict) at "q" + to_string
  out += std::to_string(i + 1);
  return out;
}

}  // namespace

std::string describe_change(const ParamSet& from, const ParamSet& to) {
  std::vector<std::string> changes;
  const auto changed = [&](const std::string& what, double a, double b) {
    if (a == b) return;  // +-inf (no limit) included
    changes.push_back(what + " " + number(a) + " -> " + number(b));
  };
  for (const ParamInfo& row : param_table()) {
    const std::string name = scene::param_symbol(row);
    if (row.type == ParamType::Number) {
      changed(name, row.value(from.params, from.sim), row.value(to.params, to.sim));
    } else if (row.type == ParamType::Flag) {
      const bool a = from.params.*row.controller_flag, b = to.params.*row.controller_flag;
      if (a != b) changes.push_back(name + (b ? " on" : " off"));
    } else {
      const VecQ& a = from.params.*row.joint_numbers;
      const VecQ& b = to.params.*row.joint_numbers;
      for (int i = 0; i < a.size() && i < b.size(); ++i) changed(name + " of " + joint_name(i), a[i], b[i]);
    }
  }
  const int n = std::min(from.limits.n, to.limits.n);
  for (int i = 0; i < n; ++i) {
    changed(joint_name(i) + "*", from.params.q_star[i], to.params.q_star[i]);
    changed(joint_name(i) + " min", from.limits.joints[i].min, to.limits.joints[i].min);
    changed(joint_name(i) + " max", from.limits.joints[i].max, to.limits.joints[i].max);
  }
  const auto same_shape = [](const auto& x, const auto& y) { return x.rows() == y.rows() && x.cols() == y.cols(); };
  const bool same_constraints = same_shape(from.limits.A, to.limits.A) && same_shape(from.limits.b, to.limits.b) &&
                                from.limits.A == to.limits.A && from.limits.b == to.limits.b;
  if (!same_constraints) changes.push_back("the linear constraints");
  if (changes.empty()) return "nothing";
  std::string out;
  const std::size_t shown = changes.size() > 4 ? 3 : changes.size();
  for (std::size_t i = 0; i < shown; ++i) out += (i ? ", " : "") + changes[i];
  if (shown < changes.size()) out += " and " + std::to_string(changes.size() - shown) + " more";
  return out;
}

void EditHistory::applied(const ParamSet& before) {
  if (undo_.size() == kDepth) undo_.erase(undo_.begin());
  undo_.push_back(before);
  redo_.clear();
}

std::optional<ParamSet> EditHistory::undo(const InForce& in_force) {
  if (undo_.empty()) return std::nullopt;
  const ParamSet back = undo_.back();
  undo_.pop_back();
  redo_.push_back(in_force(back.robot));  // what redo puts back
  return back;
}

std::optional<ParamSet> EditHistory::redo(const InForce& in_force) {
  if (redo_.empty()) return std::nullopt;
  const ParamSet next = redo_.back();
  redo_.pop_back();
  undo_.push_back(in_force(next.robot));
  return next;
}

void EditHistory::clear() {
  undo_.clear();
  redo_.clear();
}

}  // namespace mm::app

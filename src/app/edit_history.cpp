#include "app/edit_history.hpp"

namespace mm::app {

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

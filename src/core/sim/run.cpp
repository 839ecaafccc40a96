#include "core/sim/run.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace mm {

Run::Run(const RunSpec& spec) : spec_(spec) {
  if (spec_.robots.empty() || spec_.references.size() != spec_.robots.size()) {
    throw std::invalid_argument(
        "a run needs one reference per robot and at least one robot: " + std::to_string(spec_.robots.size()) +
        " robots, " + std::to_string(spec_.references.size()) + " references");
  }
  if (spec_.transport) {
    spec_.transport->object_path.prepare();
    transport_ = std::make_unique<Transport>(*spec_.transport);
  }
  for (int i = 0; i < spec_.num_robots(); ++i) {
    const ReferenceSource* reference = transport_ ? transport_->reference(i) : nullptr;
    const auto k = static_cast<std::size_t>(i);
    robots_.push_back(std::make_unique<Simulation>(spec_.robots[k], spec_.references[k], spec_.sim, reference));
  }
  share_path_rate();
}

// Each robot's rate rises to 1 in e and falls to 0 over the first half of
// e -> t; elsewhere it is 0. Their minimum is > 0 only when every robot is
// in e or in such a first half. Capping every controller to it keeps the
// robots' path parameters equal (same speed, same rate, same additions)
// and each feed-forward equal to the reference's true velocity.
void Run::share_path_rate() {
  if (!transport_) return;
  rate_ = 1.0;
  for (const auto& r : robots_) rate_ = std::min(rate_, r->controller().path_rate());
  for (const auto& r : robots_) {
    r->cap_path_rate(rate_);
    r->prepare_controls();
  }
}

void Run::step() {
  if (!transport_) {
    for (const auto& r : robots_) r->step();
    return;
  }
  for (const auto& r : robots_) r->advance();
  share_path_rate();
}

void Run::reset() {
  for (const auto& r : robots_) r->reset();
  share_path_rate();
}

Pose2 Run::fitted_pose() const {
  std::array<Vec2, kMaxCoopRobots> ee;
  for (std::size_t i = 0; i < robots_.size(); ++i) ee[i] = robots_[i]->kinematics().p_e;
  return transport_->fitted_pose(ee.data(), path_s());
}

bool Run::finite() const {
  return std::all_of(robots_.begin(), robots_.end(), [](const auto& r) { return r->finite(); });
}

Mode Run::headline_mode() const {
  for (const auto& r : robots_) {
    if (r->mode().mode != Mode::E) return r->mode().mode;
  }
  return Mode::E;
}

}  // namespace mm

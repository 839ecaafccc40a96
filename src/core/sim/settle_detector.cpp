#include "core/sim/settle_detector.hpp"

#include <bit>
#include <cstdint>

namespace mm {

namespace {

// Bit for bit: +0 and -0 differ, and so do two NaNs (a NaN never settles).
bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same(const Vec2& a, const Vec2& b) { return same(a.x(), b.x()) && same(a.y(), b.y()); }

template <typename M>
bool same_matrix(const M& a, const M& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      if (!same(a(i, j), b(i, j))) return false;
    }
  }
  return true;
}

bool same(const State& a, const State& b) {
  return same(a.x, b.x) && same(a.y, b.y) && same(a.theta, b.theta) && same_matrix(a.q, b.q);
}

bool same(const Controls& a, const Controls& b) {
  return same(a.u_v, b.u_v) && same(a.u_w, b.u_w) && same_matrix(a.u_q, b.u_q);
}

bool same(const ModeState& a, const ModeState& b) {
  return a.mode == b.mode && a.from == b.from && a.to == b.to && a.t_step == b.t_step && same(a.p_dir, b.p_dir) &&
         same(a.p_exit, b.p_exit);
}

// Every field a step reads; the arrays only as far as the robot's n joints
// fill them.
bool same(const Kinematics& a, const Kinematics& b, int n) {
  for (int i = 0; i <= n; ++i) {
    if (!same(a.points[static_cast<std::size_t>(i)], b.points[static_cast<std::size_t>(i)])) return false;
  }
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!same(a.link_end[k], b.link_end[k]) || !same(a.link_dir[k], b.link_dir[k])) return false;
  }
  return same(a.p_m, b.p_m) && same(a.p_j, b.p_j) && same(a.p_e, b.p_e) && same(a.p_em, b.p_em) && same(a.f, b.f) &&
         same(a.heading, b.heading) && same(a.lateral, b.lateral) && same_matrix(a.J, b.J) &&
         same_matrix(a.JJt, b.JJt) && same(a.sigma_min_sq, b.sigma_min_sq) && same(a.d_feas, b.d_feas) &&
         same(a.align, b.align);
}

}  // namespace

SettleDetector::SettleDetector(const Run& run) : last_(static_cast<std::size_t>(run.num_robots())) {
  for (int i = 0; i < run.num_robots(); ++i) eligible_ = eligible_ && !run.robot(i).controller().e_desired().fn;
}

bool SettleDetector::observe(const Run& run) {
  if (!eligible_) return false;
  // The state first, on every step: while it moves (nearly always), only
  // it is copied, and the rest is neither compared nor copied.
  bool state_same = true;
  for (int i = 0; i < run.num_robots(); ++i) {
    const Simulation& sim = run.robot(i);
    RobotSnapshot& last = last_[static_cast<std::size_t>(i)];
    if (state_same && same(sim.state(), last.state)) continue;
    state_same = false;
    last.state = sim.state();
  }
  if (!state_same) {
    rest_known_ = false;
    unchanged_ = 0;
    return false;
  }
  // Only a fixed reference in e counts: that is the settled outcome the
  // sweep means, and the proof above needs the reference fixed.
  bool all_same = rest_known_;
  for (int i = 0; i < run.num_robots(); ++i) {
    const Simulation& sim = run.robot(i);
    RobotSnapshot& last = last_[static_cast<std::size_t>(i)];
    if (!sim.reference().finished || sim.mode().mode != Mode::E) all_same = false;
    if (rest_known_ && same(sim.controls(), last.controls) && same(sim.mode(), last.mode) &&
        same(sim.controller().path_rate(), last.path_rate) &&
        same(sim.kinematics(), last.kin, sim.robot_spec().robot.n)) {
      continue;
    }
    all_same = false;
    last.controls = sim.controls();
    last.mode = sim.mode();
    last.path_rate = sim.controller().path_rate();
    last.kin = sim.kinematics();
  }
  rest_known_ = true;
  unchanged_ = all_same ? unchanged_ + 1 : 0;
  return unchanged_ >= kHoldSteps;
}

}  // namespace mm

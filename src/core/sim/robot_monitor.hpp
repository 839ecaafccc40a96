// Watches a run step by step and sums it up: convergence, the number of
// intervals per mode, and the guarantees' worst values.
#pragma once

#include <array>
#include <limits>

#include "core/control/conditions.hpp"
#include "core/control/switching.hpp"
#include "core/sim/simulation.hpp"

namespace mm {

// The EE hold counts as broken past this drift within one m/p stretch [m].
// Integration errors stay well below it at dt = 1 ms (at most 1.8e-6 m over
// 1000 samples of 60 s).
inline constexpr double kEeHoldTolerance = 1e-5;

// The guarantees the monitor checks over a whole run (docs/controller.md,
// "Guarantees"), one slot each in RobotSummary::broken.
enum class Guarantee : int {
  Rho,       // (10) ||J^+|| <= rho in e and the first half of e -> t
  EpsE,      // (11) d(q, F^c) >= eps^e in every mode
  EeHold,    // the EE still in m, p and t between them
  Align,     // |align| >= eps^m in m and the first half of m -> t -> p
  Bounds,    // the input bounds (8)
  Sequence,  // only e->t->m, m->t->e, m->t->p, p->t->m
  Dwell,     // an e interval after m lasts at least the T_min of the rule that ended it (conditions.hpp)
  Count
};
inline constexpr int kGuaranteeCount = static_cast<int>(Guarantee::Count);

// The one table of the guarantees, indexed by Guarantee: the summaries'
// names, and for those a sweep flags, the suffix of its CSV column
// (viol_rho) and the sweep summary's words for a breach.
struct GuaranteeInfo {
  Guarantee guarantee;
  const char* name;    // "(10) ||J^+|| <= rho in e and the first half of e -> t"
  const char* column;  // "rho" (the column viol_rho); nullptr: no column
  const char* breach;  // the sweep summary's "(10) ||J^+|| > rho"; with a column only
  const char* tag;     // the sweep summary's short name, "(10)"; with a column only
};
inline constexpr GuaranteeInfo kGuaranteeTable[kGuaranteeCount] = {
    {Guarantee::Rho, "(10) ||J^+|| <= rho in e and the first half of e -> t", "rho", "(10) ||J^+|| > rho", "(10)"},
    {Guarantee::EpsE, "(11) d(q, F^c) >= eps^e in every mode", "eps_e", "(11) d(q, F^c) < eps_e", "(11)"},
    // The tolerance is kEeHoldTolerance (robot_monitor_test checks the words).
    {Guarantee::EeHold, "EE held still in m and p", "ee_hold", "EE hold > 1e-05 m", "EE hold"},
    {Guarantee::Align, "|align| >= eps^m in m and the first half of m -> t -> p", nullptr, nullptr, nullptr},
    {Guarantee::Bounds, "input bounds (8)", nullptr, nullptr, nullptr},
    {Guarantee::Sequence, "allowed mode sequences only", nullptr, nullptr, nullptr},
    {Guarantee::Dwell, "dwell time in e: an e interval after m lasts at least its T_min", "dwell", "dwell < T_min",
     "dwell"},
};
constexpr bool guarantee_table_in_order() {
  for (int g = 0; g < kGuaranteeCount; ++g) {
    if (static_cast<int>(kGuaranteeTable[g].guarantee) != g) return false;
  }
  return true;
}
static_assert(guarantee_table_in_order(), "kGuaranteeTable is indexed by Guarantee");
inline const char* guarantee_name(Guarantee g) { return kGuaranteeTable[static_cast<int>(g)].name; }

// Where a guarantee was broken: the first time, the worst value, and the
// number of observed states that broke it.
struct Breach {
  long steps = 0;                                             // 0: kept
  double t_first = std::numeric_limits<double>::quiet_NaN();  // [s]
  double worst = std::numeric_limits<double>::quiet_NaN();    // the guarded quantity at its worst
};

struct RobotSummary {
  bool converged = false;                                         // ends in e with ||p_e - p_ref|| <= tolerance
  double t_converged = std::numeric_limits<double>::quiet_NaN();  // start of the final converged stretch [s]
  double final_error = 0.0;                                       // ||p_e - p_ref|| at the end [m]
  std::array<int, kModeCount> intervals{};  // maximal intervals per mode, indexed by Mode (e, m, p, t)
  double max_jpinv_e = 0.0;                 // max ||J^+|| over e and first halves of t that left e
  double min_d_feas = std::numeric_limits<double>::infinity();  // min d(q, F^c) over the run
  double max_ee_drift_mp = 0.0;                                 // largest EE displacement within one m/p stretch [m]
  // The inchworm: e -> t -> m switches (cycles), and the mean decrease of
  // ||p_e - p_ref|| over the e intervals that ended (NaN without one) [m].
  int cycles = 0;
  double progress_per_e = std::numeric_limits<double>::quiet_NaN();
  // The shortest e interval that began after m and ended [s], the rule that
  // ended it, and the T_min that rule's accepted condition promises (NaN:
  // none, the condition failed). NaN and None without such an interval.
  double shortest_e = std::numeric_limits<double>::quiet_NaN();
  EExit shortest_e_rule = EExit::None;
  double shortest_e_bound = std::numeric_limits<double>::quiet_NaN();
  // With platform_assist off, whether its condition (|align(q*)| > eps^m')
  // holds, so that the text summary may suggest it for an inchworm.
  bool assist_possible = false;
  // Path tracking in e: ||p_e - p_ref|| over the observed states in mode e
  // (not t) while the reference still moves, from the first such state at
  // which the EE was within sim.tolerance of it (it reached the path) on.
  // NaN and 0 steps when there are none (a set-point, or never reached).
  double track_max_e = std::numeric_limits<double>::quiet_NaN();  // [m]
  double track_rms_e = std::numeric_limits<double>::quiet_NaN();  // [m]
  long track_steps_e = 0;
  long steps = 0;
  // [push]: distance of the prop's centre to its goal at the end [m], NaN
  // without a push task; the caller fills it and clears converged unless
  // the prop is within push.tolerance.
  double push_distance = std::numeric_limits<double>::quiet_NaN();
  long wall_overlap_steps = 0;  // steps with a robot body inside a wall (Box2D world; caller fills)
  double wall_s = 0.0;          // filled by the caller
  std::array<Breach, kGuaranteeCount> broken{};
  bool broke(Guarantee g) const { return broken[static_cast<int>(g)].steps > 0; }
  bool guarantees_kept() const {
    for (const Breach& b : broken) {
      if (b.steps > 0) return false;
    }
    return true;
  }
  // Success: converged with every guarantee kept (converged alone is not).
  bool ok() const { return converged && guarantees_kept(); }
};

class RobotMonitor {
 public:
  // Call once on the initial state and after every step.
  void observe(const Simulation& sim);
  // Adds one breach of g at time t with the value `value` (worse = larger
  // when larger_is_worse).
  void breach(Guarantee g, double t, double value, bool larger_is_worse);
  const RobotSummary& summary() const { return sum_; }

 private:
  // At a change of mode, from `from` to m: the e intervals' lengths, rules and progress.
  void dwell_edge(const Simulation& sim, Mode from, const ModeState& m);
  RobotSummary sum_;
  bool started_ = false;
  Mode last_mode_ = Mode::E;
  double prev_abs_align_ = 0.0;  // |align| at the last observation [m]
  bool in_still_ = false;        // inside a stretch of m, p and t between them
  Vec2 still_start_ = Vec2::Zero();
  bool converged_now_ = false;
  bool on_path_ = false;       // the EE has reached the moving reference in e
  double track_sum_sq_ = 0.0;  // [m^2]
  // The e interval under way: its start [s], the error there [m], and
  // whether it began after m (then bounded, by dwell_ at its start).
  double e_start_t_ = 0.0;
  double e_start_err_ = 0.0;
  bool e_after_m_ = false;
  DwellBound dwell_;
  Mode before_t_ = Mode::E;    // the mode before the current or last t
  double progress_sum_ = 0.0;  // [m]
};

}  // namespace mm

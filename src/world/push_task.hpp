// The [push] task: each step it reads where the prop is in the Box2D world
// and moves the EE's set-point so that the EE pushes the prop to its goal.
// It sits above the core (which knows nothing of Box2D) and is the only
// thing that feeds the world back into the Simulation, through
// Simulation::set_target. mmsim-headless run, render and the mmsim window
// call update() right after each sim.step() and world.advance(sim).
//
// The target, all in the world frame [m]: with c the prop's centre, g the
// goal and d = (g - c) / |g - c| the push direction (held once |g - c| <
// kSteerRadius, where it would turn with any sideways slip), r the prop's extent
// along -d (its support distance) plus the EE disc's radius,
//   approach: c - (r + standoff) d, a point clear behind the prop;
//   push:     c - (r - min(press, (g - c) . d)) d, pressed into its back face,
//             so the push speed (about k_e times the press) falls to 0 at g;
//   done:     (once |g - c| <= tolerance / 2, or once c has drawn level
//             with g, (g - c) . d <= 0) the approach point at that moment,
//             fixed: the EE backs off and stays.
// The set-point itself moves toward that point at most target_speed, so it
// is Lipschitz in time and the e law's command stays continuous.
#pragma once

#include <optional>

#include "core/sim/robot_monitor.hpp"
#include "core/sim/simulation.hpp"
#include "world/world.hpp"

namespace mm {

class PushTask {
 public:
  enum class Phase { Approach, Push, Done };
  static constexpr double kStandoff = 0.1;     // [m] clearance of the approach point
  static constexpr double kSteerRadius = 0.1;  // [m] d is held within this of the goal

  // nullopt when the scenario has no [push].
  static std::optional<PushTask> from(const WorldSpec& world);

  // After sim.step() and world.advance(sim).
  void update(Simulation& sim, const World& world);

  Phase phase() const { return phase_; }
  // |g - c| now [m].
  double distance(const World& world) const;
  bool reached(const World& world) const { return distance(world) <= spec_.tolerance; }
  // Fills summary.push_distance; the run counts as converged only with the
  // prop within tolerance.
  void report(const World& world, RobotSummary& summary) const;
  const PushSpec& spec() const { return spec_; }
  const Vec2& target() const { return target_; }

 private:
  PushTask(const PushSpec& spec, const PropSpec& prop);
  // The support distance of the prop along the unit direction u, at angle [rad].
  double extent(const Vec2& u, double angle) const;

  PushSpec spec_;
  PropSpec prop_;
  Phase phase_ = Phase::Approach;
  Vec2 target_ = Vec2::Zero();
  Vec2 direction_ = Vec2::UnitX();  // last push direction d
  Vec2 hold_ = Vec2::Zero();        // Done: where the EE waits
  bool held_ = false;               // hold_ is set
  bool steered_ = false;            // direction_ is set
  bool started_ = false;
};

}  // namespace mm

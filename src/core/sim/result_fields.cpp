#include "core/sim/result_fields.hpp"

#include <array>
#include <cmath>
#include <sstream>

namespace mm {

namespace {

using R = RobotSummary;
using U = RunSummary;
using K = ResultKind;
using Scope = ResultScope;

// The text summary's numbers: 6 significant digits, as a stream writes them.
std::string text6(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

std::string converged_line(bool converged, double t_converged) {
  std::string line = std::string("converged        ") + (converged ? "yes" : "no");
  if (converged) line += " (at t = " + text6(t_converged) + " s)";
  return line + "\n";
}

// Its size follows the rows: a new result is one more row (docs/adding-a-key.md, "Adding a result").
const auto kRobotFields = std::to_array<RobotResultField>({
    {"ok", "", "1 when the robot converged and kept every guarantee.", Scope::Robot, K::Flag, kJson, nullptr, nullptr,
     [](const R& s, int) { return s.ok() ? 1.0 : 0.0; },
     [](const R& s) {
       return std::string("result           ") +
              (s.ok()                ? "ok: converged, every guarantee kept"
               : s.guarantees_kept() ? "not converged (every guarantee kept)"
                                     : "GUARANTEE BROKEN (see below)") +
              "\n";
     }},
    {"guarantees_kept", "", "1 when the run broke none of the guarantees of docs/controller.md.", Scope::Robot, K::Flag,
     kJson, nullptr, nullptr, [](const R& s, int) { return s.guarantees_kept() ? 1.0 : 0.0; }},
    {"violations", "",
     "Each broken guarantee: its name, the first time it broke, its worst value and the number of steps that broke "
     "it.",
     Scope::Robot, K::Breaches, kJson, nullptr, nullptr, nullptr},
    {"converged", "", "1 when the run ends in e within sim.tolerance of the target.", Scope::Robot, K::Flag,
     kJson | kCsv, nullptr, "  converged      {}", [](const R& s, int) { return s.converged ? 1.0 : 0.0; },
     [](const R& s) { return converged_line(s.converged, s.t_converged); }},
    {"t_converged", "s", "Start of the final converged stretch; NaN (null in JSON) if not converged.", Scope::Robot,
     K::Number, kJson | kCsv, nullptr, nullptr, [](const R& s, int) { return s.t_converged; }},
    {"final_error", "m", "Distance from the EE to its reference at the end.", Scope::Robot, K::Number, kJson | kCsv,
     "final error      {} m", "  final error    {} m", [](const R& s, int) { return s.final_error; }},
    {"intervals", "",
     "Maximal intervals in each mode (one column per mode: intervals_e .. intervals_t); intervals_t is the number "
     "of switches.",
     Scope::Robot, K::PerMode, kJson | kCsv | kCsvEach, "intervals        {}", "  intervals      {}",
     [](const R& s, int mode) { return static_cast<double>(s.intervals[static_cast<std::size_t>(mode)]); }},
    {"max_jpinv_e", "1/m", "Largest ||J^+|| over e and the first halves of transitions that left e.", Scope::Robot,
     K::Number, kJson | kCsv | kCsvEach, "max ||J^+|| in e {}", "  max ||J^+|| e  {}",
     [](const R& s, int) { return s.max_jpinv_e; }},
    {"min_d_feas", "rad or m", "Smallest distance d(q, F^c) of the joints to their limits over the run.", Scope::Robot,
     K::Number, kJson | kCsv | kCsvEach, "min d(q, F^c)    {}", "  min d(q, F^c)  {}",
     [](const R& s, int) { return s.min_d_feas; }},
    {"max_ee_drift_mp", "m", "Largest EE displacement within one stretch of m, p and the transitions between them.",
     Scope::Robot, K::Number, kJson | kCsv | kCsvEach, "max EE drift m/p {} m", "  max EE drift   {} m (m/p)",
     [](const R& s, int) { return s.max_ee_drift_mp; }},
    {kViolationFlags, "",
     "1 when the run broke the guarantee (one column per flagged guarantee: viol_rho (10), viol_eps_e (11), "
     "viol_ee_hold, the EE hold beyond 1e-5 m, viol_dwell, an e interval shorter than its T_min).",
     Scope::Robot, K::PerGuarantee, kCsv | kCsvEach, nullptr, nullptr,
     [](const R& s, int g) { return s.broke(static_cast<Guarantee>(g)) ? 1.0 : 0.0; }},
    {"cycles", "", "e -> t -> m switches: how often e ran into a bound and m brought the arm back to q*.", Scope::Robot,
     K::Count, kJson | kCsv | kCsvEach, "e-m cycles       {}", "  e-m cycles     {}",
     [](const R& s, int) { return static_cast<double>(s.cycles); }},
    {"progress_per_e", "m",
     "Mean decrease of ||p_e - p_ref|| over the e intervals that ended (each e-m cycle); NaN without one.",
     Scope::Robot, K::Number, kJson | kCsv | kCsvEach, nullptr, nullptr,
     [](const R& s, int) { return s.progress_per_e; },
     [](const R& s) {
       // Three cycles or more: the far-target gait of the paper's controller.
       if (s.cycles < 3) return std::string();
       return "inchworm         " + std::to_string(s.cycles) + " e-m cycles, " + text6(s.progress_per_e) +
              " m per cycle" +
              (s.assist_possible ? "; controller.platform_assist = true would carry the arm instead" : "") + "\n";
     }},
    {"shortest_e", "s",
     "Shortest e interval that began after m and ended (the first, from q0, and a last one that does not end are "
     "left out); NaN without one.",
     Scope::Robot, K::Number, kJson | kCsv | kCsvEach, nullptr, nullptr, [](const R& s, int) { return s.shortest_e; },
     [](const R& s) {
       if (std::isnan(s.shortest_e)) return std::string();
       return "shortest e       " + text6(s.shortest_e) + " s, ended by " + e_exit_name(s.shortest_e_rule) +
              (std::isnan(s.shortest_e_bound) ? std::string(" (no dwell bound holds for it)")
                                              : " (T_min " + text6(s.shortest_e_bound) + " s)") +
              "\n";
     }},
    {"shortest_e_rule", "",
     "The rule of (12) that ended it: sigma (||J^+|| >= rho'), distance (d(q, F^c) <= eps^e'), sigma_ahead or "
     "distance_ahead (predicted); empty without one.",
     Scope::Robot, K::Label, kJson | kCsv | kCsvEach, nullptr, nullptr,
     [](const R& s, int) { return static_cast<double>(s.shortest_e_rule); }, nullptr,
     [](int v) { return v >= 0 && v < kEExitCount ? e_exit_key(static_cast<EExit>(v)) : ""; }},
    {"shortest_e_bound", "s",
     "The T_min that rule's accepted dwell condition promises for it; NaN when its condition failed (the sigma "
     "rules' is a warning).",
     Scope::Robot, K::Number, kJson | kCsv | kCsvEach, nullptr, nullptr,
     [](const R& s, int) { return s.shortest_e_bound; }},
    {"track_max_e", "m",
     "Largest ||p_e - p_ref|| in e while the reference moves, once the EE has reached it; NaN without a path.",
     Scope::Robot, K::Number, kJson, nullptr, nullptr, [](const R& s, int) { return s.track_max_e; },
     [](const R& s) {
       if (s.track_steps_e == 0) return std::string();
       return "tracking in e    max " + text6(s.track_max_e) + " m, rms " + text6(s.track_rms_e) + " m over " +
              std::to_string(s.track_steps_e) + " steps\n";
     }},
    {"track_rms_e", "m", "Root mean square of the same tracking error.", Scope::Robot, K::Number, kJson, nullptr,
     nullptr, [](const R& s, int) { return s.track_rms_e; }},
    {"track_steps_e", "steps", "Steps the tracking error counts over.", Scope::Robot, K::Count, kJson, nullptr, nullptr,
     [](const R& s, int) { return static_cast<double>(s.track_steps_e); }},
    {"push_distance", "m", "With a [push] task: the prop's centre to its goal at the end; NaN without one.",
     Scope::Robot, K::Number, kJson, nullptr, nullptr, [](const R& s, int) { return s.push_distance; },
     [](const R& s) {
       return std::isfinite(s.push_distance) ? "prop to goal     " + text6(s.push_distance) + " m\n" : std::string();
     }},
    {"steps", "steps", "Steps simulated.", Scope::Robot, K::Count, kJson | kCsv, "steps            {}", nullptr,
     [](const R& s, int) { return static_cast<double>(s.steps); }},
    {"wall_overlap_steps", "steps", "Steps with a robot body inside a wall of the Box2D world.", Scope::Robot, K::Count,
     kJson, "wall overlaps    {} steps", nullptr,
     [](const R& s, int) { return static_cast<double>(s.wall_overlap_steps); }},
    {"wall_s", "s",
     "Wall-clock time of the run (of the sample, in a sweep); the only field that changes from run to run.",
     Scope::Robot, K::Number, kJson | kCsv, "wall time        {} s", nullptr, [](const R& s, int) { return s.wall_s; }},
});

const auto kRunFields = std::to_array<RunResultField>({
    {"converged", "", "1 when every robot converged and, in a transport, the object reached the end of its path.",
     Scope::Run, K::Flag, kJson | kCsv, nullptr, nullptr, [](const U& s, int) { return s.converged ? 1.0 : 0.0; },
     [](const U& s) { return converged_line(s.converged, s.t_converged); }},
    {"t_converged", "s", "Start of the final stretch in which all of that holds; NaN if never.", Scope::Run, K::Number,
     kJson | kCsv, nullptr, nullptr, [](const U& s, int) { return s.t_converged; }},
    {"final_error", "m", "The largest robot's final error.", Scope::Run, K::Number, kJson | kCsv, nullptr, nullptr,
     [](const U& s, int) { return s.final_error; }},
    {"guarantees_kept", "", "1 when every robot kept every guarantee.", Scope::Run, K::Flag, kJson, nullptr, nullptr,
     [](const U& s, int) { return s.guarantees_kept() ? 1.0 : 0.0; },
     [](const U& s) {
       return std::string("guarantees       ") +
              (s.guarantees_kept() ? "every robot kept every one" : "BROKEN (see the robots below)") + "\n";
     }},
    {"robots", "", "Each robot's fields, as a single robot's (the CSV's r0. ... columns).", Scope::Run, K::Robots,
     kJson | kCsv, nullptr, nullptr, nullptr},
    {kViolationFlags, "", "1 when any robot broke the guarantee (viol_rho, viol_eps_e, viol_ee_hold, viol_dwell).",
     Scope::Run, K::PerGuarantee, kCsv, nullptr, nullptr,
     [](const U& s, int g) { return s.broke(static_cast<Guarantee>(g)) ? 1.0 : 0.0; }},
    {"path_finished", "", "1 when the object's path parameter reached the end of its path.", Scope::Transport, K::Flag,
     kJson, nullptr, nullptr, [](const U& s, int) { return s.transport->path_finished ? 1.0 : 0.0; }},
    {"path_s", "m", "The shared path parameter s at the end, at most path_length.", Scope::Transport, K::Number,
     kJson | kCsv, nullptr, nullptr, [](const U& s, int) { return s.transport->path_s; },
     [](const U& s) {
       const TransportSummary& t = *s.transport;
       return "object path      s = " + text6(t.path_s) + " of " + text6(t.path_length) + " m" +
              (t.path_finished ? " (finished)" : "") + "\n";
     }},
    {"path_length", "m", "Length of the object's path.", Scope::Transport, K::Number, kJson, nullptr, nullptr,
     [](const U& s, int) { return s.transport->path_length; }},
    {"max_grasp_stretch", "m", "Largest change over the run of a distance between two EEs from its value at t = 0.",
     Scope::Transport, K::Number, kJson | kCsv, "grasp stretch    {} m (largest change of an EE-EE distance)", nullptr,
     [](const U& s, int) { return s.transport->max_grasp_stretch; }},
    {"max_object_error", "m", "Largest distance between the EE-fitted object position and its reference.",
     Scope::Transport, K::Number, kJson | kCsv, nullptr, nullptr,
     [](const U& s, int) { return s.transport->max_object_error; },
     [](const U& s) {
       return "object error     " + text6(s.transport->max_object_error) + " m, " +
              text6(s.transport->max_object_heading_error) + " rad (largest)\n";
     }},
    {"max_object_heading_error", "rad", "Largest difference between the object's fitted heading and its reference.",
     Scope::Transport, K::Number, kJson, nullptr, nullptr,
     [](const U& s, int) { return s.transport->max_object_heading_error; }},
    {"steps", "steps", "Steps simulated.", Scope::Run, K::Count, kJson | kCsv, "steps            {}", nullptr,
     [](const U& s, int) { return static_cast<double>(s.steps); }},
    {"wall_s", "s", "Wall-clock time of the run (of the sample, in a sweep).", Scope::Run, K::Number, kJson | kCsv,
     "wall time        {} s", nullptr, [](const U& s, int) { return s.wall_s; }},
});

}  // namespace

std::span<const RobotResultField> robot_result_fields() { return kRobotFields; }
std::span<const RunResultField> run_result_fields() { return kRunFields; }

std::vector<std::string> result_columns(const char* name, ResultKind kind) {
  std::vector<std::string> out;
  switch (kind) {
    case K::PerMode:
      for (const ModeInfo& m : kModeTable) out.push_back(std::string(name) + "_" + m.letter);
      break;
    case K::PerGuarantee:
      for (const GuaranteeInfo& g : kGuaranteeTable) {
        if (g.column) out.push_back(std::string(name) + "_" + g.column);
      }
      break;
    case K::Robots:
    case K::Breaches:
      break;
    case K::Flag:
    case K::Count:
    case K::Number:
    case K::Label:
      out.emplace_back(name);
      break;
  }
  return out;
}

}  // namespace mm

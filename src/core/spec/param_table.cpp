#include "core/spec/param_table.hpp"

#include <array>

#include "core/util/number_text.hpp"

namespace mm {

namespace {

using C = ControllerParams;
using S = SimParams;

ParamInfo number(std::string_view name, std::string_view symbol, std::string_view label, std::string_view unit,
                 ParamGroup group, double C::*field, std::string_view doc, std::string_view meaning) {
  ParamInfo p{"controller", name, symbol, label, unit, ParamType::Number, group, meaning, doc};
  p.controller_number = field;
  return p;
}

ParamInfo flag(std::string_view name, std::string_view label, ParamGroup group, bool C::*field, std::string_view doc,
               std::string_view meaning) {
  ParamInfo p{"controller", name, name, label, "", ParamType::Flag, group, meaning, doc};
  p.controller_flag = field;
  return p;
}

ParamInfo sim(std::string_view name, std::string_view symbol, std::string_view unit, double S::*field,
              std::string_view doc, std::string_view meaning) {
  ParamInfo p{"sim", name, symbol, name, unit, ParamType::Number, ParamGroup::Sim, meaning, doc};
  p.sim_number = field;
  return p;
}

ParamInfo joint_rates() {
  ParamInfo p{"controller",
              "u_q_max",
              "U_q",
              "U_q",
              "rad/s or m/s",
              ParamType::JointNumbers,
              ParamGroup::Bounds,
              "Joint speed bounds (8): one number for every joint, or an array with one per joint. A joint's "
              "own [[joints]] u_q_max wins over this.",
              "Input bounds (8)"};
  p.joint_numbers = &C::u_q_max;
  return p;
}

using G = ParamGroup;

// A value rule that failed, as the panel shows it.
Condition failed(std::string key, std::string rule, std::string detail) {
  Condition c;
  c.key = std::move(key);
  c.rule = std::move(rule);
  c.detail = std::move(detail);
  c.ok = false;
  return c;
}

// Its size follows the rows: a new key is one more row (docs/adding-a-key.md).
const auto kTable = std::to_array<ParamInfo>({
    number("rho", "ρ", "rho", "", G::Switching, &C::rho, "The e-law guard",
           "Bound (10): ||J+|| <= rho holds in e and in the first half of e -> t. Must exceed rho'."),
    number("rho_switch", "ρ'", "rho'", "", G::Switching, &C::rho_switch, "Switching",
           "Switch (12): e hands to m when ||J+|| reaches rho' (or is predicted to reach rho)."),
    number("eps_e", "ε^e", "eps_e", "", G::Switching, &C::eps_e, "The e-law guard",
           "Bound (11): the distance d(q, F^c) to the joint limits stays >= eps_e in every mode."),
    number("eps_e_switch", "ε^e'", "eps_e'", "", G::Switching, &C::eps_e_switch, "Switching",
           "Switch (12): e hands to m when d(q, F^c) falls to eps_e'. Must exceed eps_e."),
    number("delta_m_switch", "δ^m'", "delta_m'", "", G::Switching, &C::delta_m_switch, "Switching",
           "Switch (16): m hands back to e when ||q - q*|| <= delta_m'."),
    number("eps_m", "ε^m", "eps_m", "m", G::Switching, &C::eps_m, "The m-law guard",
           "Bound: |align| >= eps_m in m, so the EE-holding platform commands stay bounded."),
    number("eps_m_switch", "ε^m'", "eps_m'", "m", G::Switching, &C::eps_m_switch, "Switching",
           "Switch (17): m hands to p when |align| falls to eps_m'. Between eps_m and delta_p."),
    number("delta_p", "δ^p", "delta_p", "m", G::Switching, &C::delta_p, "Switching",
           "Switch (21): p hands back to m when |align| reaches delta_p (or the most a folded arm can reach)."),
    number("dtau_t", "Δτᵗ", "dtau_t", "s", G::Switching, &C::dtau_t, "t (23)",
           "Half the length of a transition t, which blends one mode's controls into the next's."),
    number("k_e", "k_e", "k_e", "1/s", G::Laws, &C::k_e, "e (13)", "Gain of the e law toward the reference point."),
    number("v_e_max", "v_e", "v_e_max", "m/s", G::Laws, &C::v_e_max, "e (13)",
           "Bound on the EE speed the e law asks for."),
    number("k_m", "k_m", "k_m", "1/s", G::Laws, &C::k_m, "m (18), with the sign corrected",
           "Gain of the m law toward q*."),
    number("w_p", "ω_p", "w_p", "rad/s", G::Laws, &C::w_p, "p (19)–(22)", "Platform turn rate in p."),
    flag("platform_assist", "platform assist", G::Laws, &C::platform_assist, "e (13)",
         "In e, the platform moves too, carrying the arm toward the shape of q*: fewer switches."),
    number("k_assist", "k_a", "k_assist", "1/s", G::Laws, &C::k_assist, "e (13)",
           "Gain of the platform-assist law in e."),
    flag("predictive_switch", "predictive switch", G::Laws, &C::predictive_switch, "Switching",
         "Also leave e (and m for p) when a bound is predicted to break within dtau_t at the measured rate."),
    number("u_v_max", "U_v", "U_v", "m/s", G::Bounds, &C::u_v_max, "Input bounds (8)",
           "Bound (8) on the platform's speed |u_v|."),
    number("u_w_max", "U_ω", "U_w", "rad/s", G::Bounds, &C::u_w_max, "Input bounds (8)",
           "Bound (8) on the platform's turn rate |u_w|."),
    joint_rates(),
    sim("dt", "dt", "s", &S::dt, "Integration", "The fixed simulation step."),
    sim("duration", "T", "s", &S::duration, "", "Simulated time of a run."),
    sim("tolerance", "tol", "m", &S::tolerance, "", "Converged: the EE is within this of the reference, in e."),
});

}  // namespace

std::span<const ParamInfo> param_table() { return kTable; }

const ParamInfo* find_param(std::string_view key) {
  for (const ParamInfo& p : kTable) {
    if (key.size() == p.section.size() + 1 + p.name.size() && key.substr(0, p.section.size()) == p.section &&
        key[p.section.size()] == '.' && key.substr(p.section.size() + 1) == p.name)
      return &p;
  }
  return nullptr;
}

std::vector<Condition> check_param_values(const ControllerParams& c, int n_joints) {
  std::vector<Condition> out;
  const auto check = [&](std::string key, double v) {
    if (!param_number_ok(v))
      out.push_back(failed(std::move(key), std::string(kParamNumberRule), "= " + number_text(v)));
  };
  for (const ParamInfo& p : kTable) {
    if (p.controller_number) check(p.key(), c.*p.controller_number);
    if (p.joint_numbers) {
      const VecQ& v = c.*p.joint_numbers;
      for (int i = 0; i < n_joints && i < v.size(); ++i) check(p.key() + "." + std::to_string(i + 1), v[i]);
    }
  }
  return out;
}

std::vector<Condition> check_sim_values(const SimParams& sim) {
  std::vector<Condition> out;
  for (const ParamInfo& row : kTable) {
    if (row.section != "sim") continue;
    const double v = sim.*row.sim_number;
    if (!param_number_ok(v)) out.push_back(failed(row.key(), std::string(kParamNumberRule), "= " + number_text(v)));
  }
  if (out.empty() && sim.duration / sim.dt > kMaxSteps) {
    out.push_back(failed("sim.duration", "at most " + number_text(kMaxSteps) + " steps are supported",
                         "duration / dt = " + number_text(sim.duration / sim.dt)));
  }
  return out;
}

std::string_view group_name(ParamGroup g) {
  switch (g) {
    case ParamGroup::Switching:
      return "Switching";
    case ParamGroup::Laws:
      return "Mode laws";
    case ParamGroup::Bounds:
      return "Input bounds";
    case ParamGroup::Sim:
      return "Simulation";
  }
  return "";
}

}  // namespace mm

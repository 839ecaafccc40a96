#include "scene/switching_plots.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/number_text.hpp"
#include "scene/notation.hpp"

namespace mm::scene {

double nice_ceil(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return 0.0;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (const double f : {1.0, 2.0, 5.0, 10.0}) {
    // A relative slack, so that 0.2 computed as 2 * 0.1 stays 0.2.
    if (v <= f * decade * (1.0 + 1e-6)) return f * decade;
  }
  return 10.0 * decade;
}

double SwitchingPlot::top(double peak) const { return std::min(std::max(nice_ceil(floor), nice_ceil(peak)), cap); }

std::vector<SwitchingPlot> switching_plots(const ControllerParams& p) {
  const auto named = [](const char* key, double v) { return key_symbol(key) + " = " + number_text(v); };
  std::vector<SwitchingPlot> out;
  // ||J^+|| is capped at 2 rho. Outside e it is unbounded near a
  // singularity; a cap of 2 rho keeps rho and rho' in the lower half, where
  // (10) and (12) act, with room above to see a value cross them. (The
  // window once capped at 2.5 rho and render at 2 rho: 2.5 only squeezed the
  // lines that matter.)
  out.push_back(
      {PlotQuantity::Jpinv,
       std::string(sym(Sym::Jpinv)) + " [1/m]",
       {{p.rho, false, false, named("rho", p.rho)}, {p.rho_switch, true, false, named("rho_switch", p.rho_switch)}},
       1.2 * p.rho,
       2.0 * p.rho});
  out.push_back({PlotQuantity::DFeas,
                 std::string(sym(Sym::DFeas)) + " [rad or m]",
                 {{p.eps_e, false, false, named("eps_e", p.eps_e)},
                  {p.eps_e_switch, true, false, named("eps_e_switch", p.eps_e_switch)}},
                 2.0 * p.eps_e_switch});
  // |align|, not its signed value: (17) and (21) compare |align| with
  // eps^m' and delta^p, so each threshold is one line, and the range holds
  // twice the detail. (The window once plotted the signed align with each
  // line twice, +-; render plotted |align|.)
  out.push_back({PlotQuantity::AbsAlign,
                 "|align| [m]",
                 {{p.eps_m, false, false, named("eps_m", p.eps_m)},
                  {p.eps_m_switch, true, false, named("eps_m_switch", p.eps_m_switch)},
                  {p.delta_p, true, true, named("delta_p", p.delta_p)}},
                 1.2 * std::max(p.delta_p, p.eps_m_switch)});
  return out;
}

}  // namespace mm::scene

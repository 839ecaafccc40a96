#include "scene/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "scene/notation.hpp"
#include "scene/palette.hpp"
#include "scene/world_shapes.hpp"

namespace mm::scene {

namespace {

// "inf" for +inf (a singular J, or no joint limits), else fixed 2 decimals.
void fmt_value(char* buf, std::size_t n, double v) {
  if (std::isinf(v)) {
    std::snprintf(buf, n, "%s", v > 0 ? "inf" : "-inf");
  } else {
    std::snprintf(buf, n, "%.2f", v);
  }
}

struct Lines {
  static constexpr int kMax = 8;
  char text[kMax][96];
  bool alarm[kMax];
  int n = 0;
  char* next(bool red) {
    alarm[n] = red;
    return text[n++];
  }
};

constexpr float kOverlayPad = 8.0f;  // [px] inside the overlay's and the legend's boxes
float overlay_line_px() { return std::round(kOverlayText * 1.35f); }
float legend_line_px() { return std::round(kLegendText * 1.45f); }

}  // namespace

float overlay_width_px() { return 2.0f * kOverlayPad + text_width_px(unicode_notation() ? 38 : 44, kOverlayText); }

float add_overlay(const Simulation& sim, const WorldSnapshot* world, Scene& out, LabelWriter& labels, bool compact) {
  const Kinematics& k = sim.kinematics();
  const ControllerParams& c = sim.robot_spec().controller;
  const ModeState& ms = sim.mode();
  Lines L;
  char v[32];
  char mode[32];
  if (ms.mode == Mode::T) {
    std::snprintf(mode, sizeof mode, "mode: t (%c -> %c)", mode_char(ms.from), mode_char(ms.to));
  } else {
    std::snprintf(mode, sizeof mode, "mode: %c", mode_char(ms.mode));
  }
  if (compact) {
    std::snprintf(L.next(false), 96, "t = %.3f s  %s", sim.time(), mode);
  } else {
    std::snprintf(L.next(false), 96, "t = %.3f s", sim.time());
    std::snprintf(L.next(false), 96, "%s", mode);
  }
  const double jp = k.jpinv();
  fmt_value(v, sizeof v, jp);
  // The thresholds in the notation of the panel and the plots
  // (scene/notation.hpp); each symbol fits a std::string's own buffer, so
  // this allocates nothing.
  const std::string rho = key_symbol("rho"), rho_s = key_symbol("rho_switch"), eps = key_symbol("eps_e"),
                    eps_s = key_symbol("eps_e_switch"), em_s = key_symbol("eps_m_switch"), dp = key_symbol("delta_p");
  std::snprintf(L.next(jp >= c.rho_switch), 96, "%s = %s  (%s %g, %s %g)", sym(Sym::Jpinv), v, rho_s.c_str(),
                c.rho_switch, rho.c_str(), c.rho);
  fmt_value(v, sizeof v, k.d_feas);
  std::snprintf(L.next(k.d_feas <= c.eps_e_switch), 96, "%s = %s  (%s %g, %s %g)", sym(Sym::DFeas), v, eps_s.c_str(),
                c.eps_e_switch, eps.c_str(), c.eps_e);
  std::snprintf(L.next(std::abs(k.align) <= c.eps_m_switch), 96, "align = %.2f m  (%s %g, %s %g)", k.align,
                em_s.c_str(), c.eps_m_switch, dp.c_str(), c.delta_p);
  if (!compact) std::snprintf(L.next(false), 96, "error = %.4f m", sim.tracking_error());
  if (world) {
    const bool now = any_overlap(*world);
    std::snprintf(L.next(now), 96, "overlap: %s  (%ld steps)", now ? "now" : "none", world->overlap_steps);
  }

  const float line = overlay_line_px();
  const float pad = kOverlayPad;
  std::size_t widest = 0;
  for (int i = 0; i < L.n; ++i) widest = std::max(widest, char_count(L.text[i]));
  const float x0 = kOverlayMargin, y0 = kOverlayMargin;
  const float bottom = y0 + 2.0f * pad + L.n * line;
  out.screen_rects.push_back(
      {{x0, y0}, {x0 + 2.0f * pad + text_width_px(widest, kOverlayText), bottom}, palette::panel});
  for (int i = 0; i < L.n; ++i) {
    labels.add(L.text[i], {x0 + pad, y0 + pad + i * line}, true, kOverlayText,
               L.alarm[i] ? palette::alarm : palette::ink);
  }
  return bottom;
}

int overlay_lines(int height, bool world) { return (height < kCompactOverlayHeight ? 4 : 6) + (world ? 1 : 0); }

Vec2 overlay_block_px(int lines, bool legend) {
  const double bottom = kOverlayMargin + 2.0 * kOverlayPad + lines * overlay_line_px();
  const double legend_h = legend ? kOverlayMargin + 2.0 * kOverlayPad + 4 * legend_line_px() : 0.0;
  return {kOverlayMargin + overlay_width_px(), bottom + legend_h};
}

void add_legend(std::optional<Mode> current, float y, Scene& out, LabelWriter& labels) {
  const float line = legend_line_px();
  const float pad = kOverlayPad, swatch = kLegendText, gap = 8.0f;
  const float marker = text_width_px(2, kLegendText);  // room for "> "
  const float x0 = kOverlayMargin, y0 = y + kOverlayMargin;
  float widest = 0.0f;
  for (const ModeInfo& e : kModeTable) widest = std::max(widest, text_width_px(char_count(e.legend), kLegendText));
  const float x1 = x0 + 2.0f * pad + marker + swatch + gap + widest;
  out.screen_rects.push_back({{x0, y0}, {x1, y0 + 2.0f * pad + 4 * line}, palette::panel});
  float row = y0 + pad;
  for (const ModeInfo& e : kModeTable) {
    const bool now = current && e.mode == *current;
    const bool muted = current && !now;
    const Color& col = mode_color(e.mode);
    if (now)
      out.screen_rects.push_back({{x0 + 2.0f, row - 2.0f}, {x1 - 2.0f, row + line - 2.0f}, with_alpha(col, 0.2f)});
    const float sx = x0 + pad + marker;
    const float sy = row + 0.5f * (line - swatch) - 2.0f;
    out.screen_rects.push_back({{sx, sy}, {sx + swatch, sy + swatch}, col});
    if (now) labels.add(">", {x0 + pad, row}, true, kLegendText, palette::ink);
    labels.add(e.legend, {sx + swatch + gap, row}, true, kLegendText, muted ? palette::ink_muted : palette::ink);
    row += line;
  }
}

}  // namespace mm::scene

#include "ui/panel_plots.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // RenderCheckMark
#include <imgui_stdlib.h>    // InputText on std::string
#include <algorithm>
#include <vector>
#include "core/control/q_star_fit.hpp"
#include "core/spec/param_table.hpp"
#include "core/util/number_text.hpp"
#include "scene/notation.hpp"
#include "ui/mode_badge.hpp"
#include "ui/panel_edit.hpp"
#include "ui/run_controls.hpp"
#include "ui/text_wrap.hpp"
#include <cmath>
#include <cstdio>
#include "scene/switching_plots.hpp"
#include "ui/panel_widgets.hpp"
#include "ui/plot_axes.hpp"

namespace mm::ui {

namespace {

// The plots' colours: a hard bound solid red, a switching threshold dashed
// red (as in render --plot), a reference line grey, the series ink.
const ImU32 kBoundCol = IM_COL32(214, 39, 40, 255);
const ImU32 kZeroCol = IM_COL32(160, 160, 160, 255);
const ImU32 kInkCol = IM_COL32(30, 30, 30, 255);
const ImU32 kAxisText = IM_COL32(90, 90, 90, 255);

// A horizontal line across the plot: a bound, a threshold or zero; named
// in the legend unless its label is empty (the mirror -eps of +eps).
struct Threshold {
  float value;
  ImU32 color;
  bool dashed = false;
  std::string label = {};
};

// The plot area of one plot: a left margin for the y axis's numbers, and
// the value range padded by 8 % so that no line sits on the border.
struct PlotArea {
  ImVec2 p0, p1;  // inner rectangle [px]
  float lo, hi;   // value range shown
  float y(float v) const { return p1.y - (std::clamp(v, lo, hi) - lo) / (hi - lo) * (p1.y - p0.y); }
};

constexpr float kAxis = 34.0f;  // room for "-1.5" left of a plot [px]

PlotArea plot_frame(float lo, float hi, float height) {
  const ImVec2 c = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  const float pad = 0.08f * (hi - lo);
  PlotArea a{{c.x + kAxis, c.y}, {c.x + w, c.y + height}, lo - pad, hi + pad};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a.p0, a.p1, IM_COL32(250, 250, 250, 255));
  dl->AddRect(a.p0, a.p1, IM_COL32(180, 180, 180, 255));
  ImGui::Dummy(ImVec2(w, height));
  return a;
}

// A short sample of a line [px], solid or dashed, in the text line.
void line_swatch(ImU32 color, bool dashed, float thickness) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = 18.0f, y = p.y + 0.5f * ImGui::GetTextLineHeight();
  if (dashed) {
    for (float x = 0; x < w; x += 8.0f) dl->AddLine(ImVec2(p.x + x, y), ImVec2(p.x + std::min(x + 4.0f, w), y), color);
  } else {
    dl->AddLine(ImVec2(p.x, y), ImVec2(p.x + w, y), color, thickness);
  }
  ImGui::Dummy(ImVec2(w, ImGui::GetTextLineHeight()));
  ImGui::SameLine(0.0f, 3.0f);
}

// The plot's title line as its legend: the series in ink, then each named
// line in its style with its value ("ρ' = 4"), wrapping as room runs out.
void legend(const std::string& series, const std::vector<Threshold>& lines) {
  const float right = ImGui::GetWindowContentRegionMax().x;
  const auto entry = [&](ImU32 color, bool dashed, float thickness, const std::string& text) {
    const float w = 21.0f + ImGui::CalcTextSize(text.c_str()).x;
    if (ImGui::GetCursorPosX() + w > right) ImGui::NewLine();
    line_swatch(color, dashed, thickness);
    ImGui::TextUnformatted(text.c_str());
    ImGui::SameLine(0.0f, 12.0f);
  };
  ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kAxis);
  entry(kInkCol, false, 1.5f, series);
  for (const Threshold& th : lines) {
    if (!th.label.empty()) entry(th.color, th.dashed, 1.0f, th.label);
  }
  ImGui::NewLine();
}

// A y-axis number for value v at height y, right-aligned left of the plot.
void y_label(const PlotArea& a, float v, float y) {
  char text[16];
  std::snprintf(text, sizeof text, "%.3g", v);
  const ImVec2 size = ImGui::CalcTextSize(text);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddText(ImVec2(a.p0.x - size.x - 4.0f, y - 0.5f * size.y), kAxisText, text);
  dl->AddLine(ImVec2(a.p0.x - 3.0f, y), ImVec2(a.p0.x, y), kAxisText);
}

// A threshold line at height y (spread from its neighbours: plot_axes.hpp).
void h_line(const PlotArea& a, const Threshold& th, float y) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (!th.dashed) {
    dl->AddLine(ImVec2(a.p0.x, y), ImVec2(a.p1.x, y), th.color, 1.0f);
    return;
  }
  for (float x = a.p0.x; x < a.p1.x; x += 8.0f) {
    dl->AddLine(ImVec2(x, y), ImVec2(std::min(x + 4.0f, a.p1.x), y), th.color, 1.0f);
  }
}

// The chosen robot's samples over the last window_s seconds, mapped across
// the plot area: samples is null while there are fewer than two.
struct TimeWindow {
  const PlotBuffer* samples = nullptr;
  double t0 = 0.0, span = 1.0;  // [s]
  float x0 = 0.0f, x1 = 0.0f;   // [px]
  float x(double t) const { return x0 + static_cast<float>((t - t0) / span) * (x1 - x0); }
  double t(float x) const { return t0 + static_cast<double>((x - x0) / (x1 - x0)) * span; }
};

TimeWindow time_window(const PanelModel& m, const PlotArea& a) {
  TimeWindow w;
  if (m.plots.empty()) return w;
  const PlotBuffer& pb = m.plots[static_cast<std::size_t>(m.robot)];
  if (pb.size() < 2) return w;
  w.samples = &pb;
  w.span = m.plot_window_s;
  w.t0 = pb.time(pb.size() - 1) - w.span;
  w.x0 = a.p0.x;
  w.x1 = a.p1.x;
  return w;
}

// The largest |value| of a series over the chosen robot's plot window.
float window_max(const PanelModel& m, int series) {
  if (m.plots.empty()) return 0.0f;
  const PlotBuffer& pb = m.plots[static_cast<std::size_t>(m.robot)];
  if (pb.size() == 0) return 0.0f;
  return pb.max_abs(series, pb.time(pb.size() - 1) - m.plot_window_s);
}

// Under the pointer (the window only): a vertical line at the sample
// nearest to it in time, and the read-out of that sample as a tooltip.
// The read-out is also kept in m.readout, for --echo-input.
void hover_readout(PanelModel& m, const PlotArea& a, const TimeWindow& w, int series, const char* name) {
  if (!m.interactive || w.samples == nullptr || !ImGui::IsWindowHovered() || !ImGui::IsMouseHoveringRect(a.p0, a.p1))
    return;
  const int i = w.samples->nearest(w.t(ImGui::GetIO().MousePos.x));
  if (i < 0 || w.samples->time(i) < w.t0) return;
  const float x = w.x(w.samples->time(i));
  ImGui::GetWindowDrawList()->AddLine(ImVec2(x, a.p0.y), ImVec2(x, a.p1.y), IM_COL32(120, 120, 120, 200));
  m.readout = readout_text(*w.samples, i, series, name);
  ImGui::SetTooltip("%s", m.readout.c_str());
}

// A plot's key for --print-item: plot.NAME, NAME its trace column.
std::string plot_key(int series) {
  switch (series) {
    case kMode:
      return "plot.mode";
    case kJpinv:
      return "plot.jpinv";
    case kDFeas:
      return "plot.d_feas";
    case kAlign:
      return "plot.align";
    case kUv:
      return "plot.u_v";
    case kUw:
      return "plot.u_w";
    default:
      return "plot." + std::to_string(series);
  }
}

// Ticks along the bottom of a plot at whole multiples of a 1-2-5 step of
// the time shown, and, under the last plot of the section (labels), their
// times [s].
void time_ticks(const PlotArea& a, const TimeWindow& w, bool labels) {
  if (w.samples == nullptr) {
    if (labels) ImGui::Dummy(ImVec2(0.0f, ImGui::GetTextLineHeight()));
    return;
  }
  const double step = time_tick_step(w.span, w.x1 - w.x0);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (double t = std::ceil(w.t0 / step) * step; t <= w.t0 + w.span + 1e-9; t += step) {
    if (t < 0.0) continue;
    const float x = w.x(t);
    dl->AddLine(ImVec2(x, a.p1.y - 4.0f), ImVec2(x, a.p1.y), kAxisText);
    if (!labels) continue;
    char text[16];
    std::snprintf(text, sizeof text, "%g", std::round(t / step) * step);
    const float tw = ImGui::CalcTextSize(text).x;
    dl->AddText(ImVec2(std::clamp(x - 0.5f * tw, a.p0.x, a.p1.x - tw), a.p1.y + 1.0f), kAxisText, text);
  }
  if (labels) {
    const char* unit = "t [s]";
    dl->AddText(ImVec2(a.p0.x - ImGui::CalcTextSize(unit).x - 4.0f, a.p1.y + 1.0f), kAxisText, unit);
    ImGui::Dummy(ImVec2(0.0f, ImGui::GetTextLineHeight()));
  }
}

// The last window_s seconds of one series, with its legend, its
// thresholds, the range's ends and every threshold numbered on the y axis;
// time ticks along the bottom, numbered under the section's last plot.
void plot(const std::string& name, PanelModel& m, int series, float lo, float hi, const std::vector<Threshold>& lines,
          float height = 70, bool t_labels = false) {
  legend(name, lines);
  const PlotArea a = plot_frame(lo, hi, height);
  note_item(m, plot_key(series).c_str());
  // Numbers at the range's ends and at each line, none within 11 px of
  // another (the font is 13 px high).
  std::vector<float> labelled;
  const auto label = [&](float v, float y) {
    for (float other : labelled) {
      if (std::abs(other - y) < 11.0f) return;
    }
    labelled.push_back(y);
    y_label(a, v, y);
  };
  label(lo, a.y(lo));
  label(hi, a.y(hi));
  if (lo < 0.0f && hi > 0.0f) label(0.0f, a.y(0.0f));
  // Lines closer than 4 px would blur into one band: spread apart.
  std::vector<float> ys;
  for (const Threshold& th : lines) ys.push_back(a.y(th.value));
  ys = spread_lines(ys, 4.0f);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    h_line(a, lines[i], ys[i]);
    label(lines[i].value, ys[i]);
  }
  const TimeWindow w = time_window(m, a);
  time_ticks(a, w, t_labels);
  if (w.samples == nullptr) return;
  const PlotBuffer& pb = *w.samples;
  const int n = pb.size();
  const double t0 = w.t0;
  const auto x_of = [&](double t) { return w.x(t); };
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImVec2 prev{};
  bool have = false;
  for (int i = 0; i < n; ++i) {
    if (pb.time(i) < t0) continue;
    const float v = pb.value(series, i);
    if (!std::isfinite(v)) {
      have = false;
      continue;
    }
    const ImVec2 q(x_of(pb.time(i)), a.y(v));
    if (have) dl->AddLine(prev, q, kInkCol, 1.2f);
    prev = q;
    have = true;
  }
  // The read-out names the series without its unit: "‖J⁺‖ = 3.21".
  hover_readout(m, a, w, series, name.substr(0, name.find(" [")).c_str());
}

// The mode over the window: one row per mode, labelled e m p t on the y
// axis, each stretch drawn in its mode's colour (the mode table).
void mode_plot(PanelModel& m) {
  ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kAxis);
  ImGui::TextUnformatted("mode");
  const PlotArea a = plot_frame(0.0f, 3.0f, 48.0f);
  note_item(m, plot_key(kMode).c_str());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (const ModeInfo& mi : kModeTable) {
    const char text[2] = {mi.letter, 0};
    const float y = a.y(static_cast<float>(static_cast<int>(mi.mode)));
    dl->AddText(ImVec2(a.p0.x - 12.0f, y - 0.5f * ImGui::GetTextLineHeight()), kAxisText, text);
    dl->AddLine(ImVec2(a.p0.x, y), ImVec2(a.p1.x, y), IM_COL32(225, 225, 225, 255));
  }
  const TimeWindow w = time_window(m, a);
  time_ticks(a, w, false);
  if (w.samples == nullptr) return;
  const PlotBuffer& pb = *w.samples;
  const int n = pb.size();
  const double t0 = w.t0;
  const auto x_of = [&](double t) { return w.x(t); };
  for (int i = 1; i < n; ++i) {
    if (pb.time(i) < t0) continue;
    const int mode = static_cast<int>(pb.value(kMode, i - 1));
    const ImU32 col = ImGui::GetColorU32(mode_colour(static_cast<Mode>(mode)));
    const float y = a.y(static_cast<float>(mode));
    dl->AddLine(ImVec2(x_of(std::max(t0, pb.time(i - 1))), y), ImVec2(x_of(pb.time(i)), y), col, 3.0f);
  }
  hover_readout(m, a, w, kMode, "mode");
}

}  // namespace

void plots_section(const Simulation& sim, PanelModel& m) {
  if (!section("Plots", m)) return;
  const ControllerParams& p = sim.controller().params();
  if (m.interactive) {
    ImGui::SetNextItemWidth(160);
    ImGui::SliderFloat("window [s]", &m.plot_window_s, 2.0f, 60.0f, "%.0f");
  }
  // Offline a frame cannot scroll: the plots of the switching quantities
  // are shorter, and the controls' plots are left out, so that every
  // section fits a 720-pixel frame.
  const float h = m.interactive ? 70.0f : 44.0f;
  mode_plot(m);
  // The switching plots' lines and ranges come from their one table
  // (scene/switching_plots.hpp), which render --plot draws too.
  for (const scene::SwitchingPlot& sp : scene::switching_plots(p)) {
    const int series = sp.quantity == scene::PlotQuantity::Jpinv   ? kJpinv
                       : sp.quantity == scene::PlotQuantity::DFeas ? kDFeas
                                                                   : kAlign;
    std::vector<Threshold> lines;
    for (const scene::PlotLine& l : sp.lines) {
      lines.push_back({static_cast<float>(l.value), l.reference ? kZeroCol : kBoundCol, l.dashed, l.label});
    }
    // Offline the |align| plot is the last: its ticks are numbered.
    const bool last = !m.interactive && sp.quantity == scene::PlotQuantity::AbsAlign;
    plot(sp.title, m, series, 0.0f, static_cast<float>(sp.top(window_max(m, series))), lines, h, last);
  }
  if (!m.interactive) return;
  const float uv = static_cast<float>(p.u_v_max), uw = static_cast<float>(p.u_w_max);
  plot("u_v [m/s]", m, kUv, -uv, uv, {{0.0f, kZeroCol}}, 50);
  plot("u_w [rad/s]", m, kUw, -uw, uw, {{0.0f, kZeroCol}}, 50, true);
}

}  // namespace mm::ui

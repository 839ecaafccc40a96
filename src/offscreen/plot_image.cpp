#include "offscreen/plot_image.hpp"

#include <functional>

#include "offscreen/compare_plot.hpp"
#include "render/png_encoder.hpp"
#include "scene/scene.hpp"

namespace mm::offscreen {

namespace {

// A chart of w x h [px] that build fills (in plot_camera's pixels), drawn
// by renderer into gl, resized to it, as PNG bytes.
std::vector<std::uint8_t> chart_png(OsMesaContext& gl, render::Renderer& renderer, int w, int h,
                                    const std::function<void(scene::Scene&)>& build) {
  gl.resize(w, h);
  scene::Scene chart;
  build(chart);
  renderer.draw(chart, plot_camera(w, h));
  std::vector<std::uint8_t> rgba, png;
  renderer.read_pixels(rgba);
  render::encode_png(rgba.data(), w, h, png);
  return png;
}

// The same in an off-screen context and renderer of its own.
std::vector<std::uint8_t> chart_png(int w, int h,
                                    const std::function<void(const render::Font&, scene::Scene&)>& build) {
  OsMesaContext gl(w, h);
  render::Renderer renderer;
  renderer.init();
  return chart_png(gl, renderer, w, h, [&](scene::Scene& chart) { build(renderer.font(), chart); });
}

}  // namespace

std::vector<std::uint8_t> plot_png(OsMesaContext& gl, render::Renderer& renderer, const std::vector<PlotSeries>& series,
                                   const PlotInfo& info) {
  const int w = kPlotWidth, h = plot_height(static_cast<int>(series.size()));
  return chart_png(gl, renderer, w, h,
                   [&](scene::Scene& chart) { build_plot_scene(series, info, renderer.font(), w, h, chart); });
}

std::vector<std::uint8_t> plot_png(const std::vector<PlotSeries>& series, const PlotInfo& info) {
  const int w = kPlotWidth, h = plot_height(static_cast<int>(series.size()));
  return chart_png(
      w, h, [&](const render::Font& font, scene::Scene& chart) { build_plot_scene(series, info, font, w, h, chart); });
}

std::vector<std::uint8_t> compare_plot_png(const study::PairedComparison& c) {
  return chart_png(kComparePlotWidth, kComparePlotHeight,
                   [&](const render::Font& font, scene::Scene& chart) { build_compare_plot_scene(c, font, chart); });
}

void write_png(AtomicFile& file, const std::vector<std::uint8_t>& png) {
  file.stream().write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  file.commit();
}

}  // namespace mm::offscreen

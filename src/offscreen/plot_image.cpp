#include "offscreen/plot_image.hpp"

#include "offscreen/compare_plot.hpp"
#include "render/png_encoder.hpp"
#include "scene/scene.hpp"

namespace mm::offscreen {

std::vector<std::uint8_t> plot_png(OsMesaContext& gl, render::Renderer& renderer, const std::vector<PlotSeries>& series,
                                   const PlotInfo& info) {
  const int w = kPlotWidth, h = plot_height(static_cast<int>(series.size()));
  gl.resize(w, h);
  scene::Scene chart;
  build_plot_scene(series, info, renderer.font(), w, h, chart);
  renderer.draw(chart, plot_camera(w, h));
  std::vector<std::uint8_t> rgba, png;
  renderer.read_pixels(rgba);
  render::encode_png(rgba.data(), w, h, png);
  return png;
}

std::vector<std::uint8_t> plot_png(const std::vector<PlotSeries>& series, const PlotInfo& info) {
  OsMesaContext gl(kPlotWidth, plot_height(static_cast<int>(series.size())));
  render::Renderer renderer;
  renderer.init();
  return plot_png(gl, renderer, series, info);
}

void write_png(AtomicFile& file, const std::vector<std::uint8_t>& png) {
  file.stream().write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  file.commit();
}

std::vector<std::uint8_t> compare_plot_png(const study::PairedComparison& c) {
  const int w = kComparePlotWidth, h = kComparePlotHeight;
  OsMesaContext gl(w, h);
  render::Renderer renderer;
  renderer.init();
  scene::Scene chart;
  build_compare_plot_scene(c, renderer.font(), chart);
  renderer.draw(chart, plot_camera(w, h));
  std::vector<std::uint8_t> rgba, png;
  renderer.read_pixels(rgba);
  render::encode_png(rgba.data(), w, h, png);
  return png;
}

}  // namespace mm::offscreen

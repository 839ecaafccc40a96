// The --plot chart (offscreen/plot.hpp) as a PNG file's bytes. render
// draws it with its own renderer after the frames; run, which draws
// nothing else, gets a context of the chart's size for it alone, so that a
// plot needs no frames.
#pragma once

#include <cstdint>
#include <vector>

#include "core/study/paired_compare.hpp"
#include "core/util/atomic_file.hpp"
#include "offscreen/osmesa_context.hpp"
#include "offscreen/plot.hpp"
#include "render/gl_renderer.hpp"

namespace mm::offscreen {

// Drawn by renderer into gl, which is resized to the chart.
std::vector<std::uint8_t> plot_png(OsMesaContext& gl, render::Renderer& renderer, const std::vector<PlotSeries>& series,
                                   const PlotInfo& info);
// Drawn in an off-screen context of its own; throws std::runtime_error
// when none can be made.
std::vector<std::uint8_t> plot_png(const std::vector<PlotSeries>& series, const PlotInfo& info);
// The chart of a paired comparison (offscreen/compare_plot.hpp), likewise.
std::vector<std::uint8_t> compare_plot_png(const study::PairedComparison& c);

// Writes png into file and commits it (IoError on failure).
void write_png(AtomicFile& file, const std::vector<std::uint8_t>& png);

}  // namespace mm::offscreen

# mm_offscreen: rendering without a display: the OSMesa context, PNG frames
# written by a worker, the ffmpeg video pipe, --resume and the --plot chart.
# OSMesa is the GL provider.
add_library(mm_offscreen STATIC
  finished_frames.cpp
  frame_sink.cpp
  osmesa_context.cpp
  plot.cpp
  plot_image.cpp
  compare_plot.cpp
  resume.cpp
  video_pipe.cpp)
target_link_libraries(mm_offscreen PUBLIC mm_render PkgConfig::OSMESA PNG::PNG Threads::Threads)

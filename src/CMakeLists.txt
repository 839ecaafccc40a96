# The layers, from the core up. Each folder defines its own library (or,
# for app, the window's program) with an explicit source list.
add_subdirectory(core)
foreach(layer world scene render ui cli offscreen frame app)
  add_subdirectory(${layer})
endforeach()

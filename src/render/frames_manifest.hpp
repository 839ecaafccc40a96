// DIR/frames.json: what a render wrote, for tools and tests. The camera is
// included so that a world point can be projected onto a frame exactly as
// the renderer did (scene/camera.hpp: pixels from the top-left, y down).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/control/mode.hpp"
#include "scene/camera.hpp"

namespace mm::render {

struct FrameRecord {
  long index = 0;
  double t = 0.0;  // frame time k / fps [s]
  long step = 0;   // the sim step shown; its time is step * dt [s]
  Mode mode = Mode::E;
};

// What `mmsim-headless render --resume` compares before it reuses frames:
// the arguments that decide the pictures, beyond fps and size.
struct RenderKey {
  double duration = 0.0;  // [s]
  bool panel = false;
  std::string panel_sections;  // --panel-sections as given, "" without it
  std::string scenario_key;    // digest of the scenario in force (--set applied)
};

struct FramesManifest {
  double fps = 30.0;
  int width = 0, height = 0;  // [px]
  double dt = 0.0;            // sim step [s]
  std::string scenario_name, scenario_source;
  scene::Camera camera;
  std::vector<FrameRecord> frames;
  // false while a render is under way, or after it failed: frames lists
  // the frames finished so far (each a complete PNG).
  bool complete = true;
  std::optional<RenderKey> render;  // written as "render" when set
};

// The name of frame index in a sequence: "frame_000042.png".
std::string frame_file_name(long index);

// The manifest as one JSON object (numbers locale-independent, shortest
// round-trip form), with a final newline.
std::string manifest_json(const FramesManifest& m);

}  // namespace mm::render

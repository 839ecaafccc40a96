// A plain draw list in world coordinates [m] with colours and layers: what
// the renderer draws, with no GL type in it. Built by build_scene().
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mm::scene {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;  // linear 0..1, straight (not premultiplied) alpha
};

// Back to front. Items of a lower layer are drawn first. Platform (chassis
// and wheels) sits under Robot (links, heading arrow) so that the links are
// drawn over the chassis whatever order the renderer gives the kinds.
enum class Layer : std::uint8_t {
  Background,
  Grid,
  Path,
  Walls,
  Props,
  Trail,
  Ghosts,
  Platform,
  Robot,
  Joints,
  Markers,
  Count
};

struct P2 {
  float x = 0, y = 0;  // world [m]
};

// A filled disc, or a ring when stroke > 0 (the ring's width [m], centred on r).
struct Disc {
  P2 c;
  float r = 0;
  float stroke = 0;
  Color color;
  Layer layer = Layer::Robot;
};

// A segment with round caps: lines, links, arrows' shafts. width [m] is the
// full thickness. pixel_width > 0 overrides it with a width in pixels (grid
// lines, outlines), so it stays crisp at any zoom.
struct Capsule {
  P2 a, b;
  float width = 0;
  float pixel_width = 0;
  Color color;
  Layer layer = Layer::Robot;
};

// An oriented rectangle: centre, half extents [m], angle [rad]; outlined
// when stroke > 0 (outline width [m]).
struct Box {
  P2 c;
  P2 half;
  float angle = 0;
  float stroke = 0;
  Color color;
  Layer layer = Layer::Robot;
};

// An arc of a circle from angle a0 to a1 [rad] (counter-clockwise), width [m].
struct Arc {
  P2 c;
  float r = 0;
  float a0 = 0, a1 = 0;
  float width = 0;
  Color color;
  Layer layer = Layer::Joints;
};

// A filled ellipse: centre, semi-axes [m], angle of the first axis [rad];
// outlined when stroke > 0.
struct Ellipse {
  P2 c;
  P2 axes;
  float angle = 0;
  float stroke = 0;
  Color color;
  Layer layer = Layer::Markers;
};

// Text. World-anchored (at a point in m) or screen-anchored (pixels from
// the top-left corner, for the overlay and the legend). size in pixels.
struct Label {
  std::string text;
  P2 at;
  bool screen = false;
  float size = 14;
  Color color;
};

// A screen-space filled rectangle in pixels from the top-left: overlay
// backgrounds, legend swatches, the scale bar.
struct ScreenRect {
  P2 min, max;
  Color color;
};

struct Scene {
  Color clear{0.97f, 0.97f, 0.96f, 1};
  std::vector<Disc> discs;
  std::vector<Capsule> capsules;
  std::vector<Box> boxes;
  std::vector<Arc> arcs;
  std::vector<Ellipse> ellipses;
  std::vector<Label> labels;             // drawn after all shapes
  std::vector<ScreenRect> screen_rects;  // drawn after shapes, before labels

  // Every shape but the labels, which a LabelWriter reuses frame to frame.
  void clear_shapes() {
    discs.clear();
    capsules.clear();
    boxes.clear();
    arcs.clear();
    ellipses.clear();
    screen_rects.clear();
  }
  void clear_all() {
    clear_shapes();
    labels.clear();
  }
};

}  // namespace mm::scene

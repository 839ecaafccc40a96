// Scene screen rects and labels -> screen-space quads: the rects first, then
// the labels, each in the order of the scene's vectors.
//
// A label's `at` is the top-left corner of its text box: in pixels for a
// screen label, the projection of the world point for a world label.
#pragma once

#include <vector>

#include "render/font.hpp"
#include "render/quad_instance.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace mm::render {

// Replaces out's contents; reuses its capacity.
void collect_overlay(const scene::Scene& scene, const scene::Camera& camera, const Font& font,
                     std::vector<QuadInstance>& out);

}  // namespace mm::render

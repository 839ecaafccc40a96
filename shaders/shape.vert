#version 330 core
// One instanced quad per shape, sized to the shape plus half a pixel: the
// coverage ramp of shape.frag reaches 0 half a pixel outside the edge. The corner comes from gl_VertexID (triangle strip),
// so there is no vertex buffer, only the per-instance attributes
// (render/shape_instances.hpp gives their meaning per kind).
//
// SHAPE_KIND is defined by the renderer: one program per kind, so that each
// compiles to its own distance function only. (A software rasterizer runs
// every side of a branch on its SIMD lanes; an uber-shader would pay for
// the arc's trigonometry on every pixel of every line.)
layout(location = 0) in vec4 a_geom;
layout(location = 1) in vec4 a_param;  // x, y: per kind; z: kind
layout(location = 2) in vec4 a_color;

uniform vec2 u_center;  // camera centre [m]
uniform vec2 u_scale;   // 2 * pixels_per_meter / viewport size: metres -> NDC
uniform float u_ppm;    // pixels per metre

flat out vec4 v_shape;  // the shape in its own frame [m]
flat out vec4 v_color;  // sRGB-encoded, straight alpha
out vec2 v_local;       // this fragment in the shape's frame [m]

const int kDisc = 0, kCapsule = 1, kBox = 2, kArc = 3, kEllipse = 4;
const int kind = SHAPE_KIND;

// Scene colours are linear; the framebuffer holds sRGB-encoded bytes, the
// same as what Dear ImGui draws over it. Blending happens on the encoded
// values, as in most 2-D toolkits. Once per vertex: the colour is flat.
vec3 linear_to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
  // Thin lines are the common case, and a software rasterizer pays for
  // every pixel row of a quad along its whole length.
  float margin = 0.5 / u_ppm;
  vec2 c = a_geom.xy;
  vec2 axis = vec2(1.0, 0.0);
  vec2 ext;
  if (kind == kDisc) {
    ext = vec2(a_param.x + 0.5 * a_param.y);
    v_shape = vec4(a_param.x, a_param.y, 0.0, 0.0);
  } else if (kind == kCapsule) {
    vec2 d = a_geom.zw - a_geom.xy;
    float len = length(d);
    if (len > 0.0) axis = d / len;
    c = 0.5 * (a_geom.xy + a_geom.zw);
    // pixel_width, when set, wins over the width in metres.
    float half_w = 0.5 * (a_param.y > 0.0 ? a_param.y / u_ppm : a_param.x);
    ext = vec2(0.5 * len + half_w, half_w);
    v_shape = vec4(0.5 * len, half_w, 0.0, 0.0);
  } else if (kind == kBox || kind == kEllipse) {
    axis = vec2(cos(a_param.x), sin(a_param.x));
    ext = a_geom.zw + 0.5 * a_param.y;
    v_shape = vec4(a_geom.zw, a_param.y, 0.0);
  } else {  // arc: the whole circle's square; the fragment stage cuts it
    ext = vec2(a_geom.z + 0.5 * a_geom.w);
    v_shape = vec4(a_geom.z, a_geom.w, a_param.x, a_param.y);
  }
  ext += margin;
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  v_local = corner * ext;
  vec2 world = c + axis * v_local.x + vec2(-axis.y, axis.x) * v_local.y;
  gl_Position = vec4((world - u_center) * u_scale, 0.0, 1.0);
  v_color = vec4(linear_to_srgb(a_color.rgb), a_color.a);
}

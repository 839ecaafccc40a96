#version 330 core
// Axis-aligned grid hairlines as GL_LINES, one instance per capsule of
// shape.vert's layout. A line's fragments are the pixels it crosses, each
// shaded once; the same line as a capsule quad is two long thin triangles
// that llvmpipe shades stamp by stamp (4x4 px) along the whole length,
// each stamp once per triangle, mostly for pixels outside the line.
//
// A line of w pixels is drawn in w passes of 1 px, offset across the line
// by u_pass - (w - 1) / 2 pixels, so it covers the same w pixel rows (or
// columns) as the capsule does, without the capsule's soft half-pixel edges.
layout(location = 0) in vec4 a_geom;   // from.x from.y to.x to.y [m]
layout(location = 1) in vec4 a_param;  // y: width [px]
layout(location = 2) in vec4 a_color;  // linear, straight alpha

uniform vec2 u_center;  // camera centre [m]
uniform vec2 u_scale;   // 2 * pixels_per_meter / viewport size: metres -> NDC
uniform float u_ppm;    // pixels per metre
uniform float u_pass;   // which 1 px pass of the line this draw is

flat out vec4 v_color;  // sRGB-encoded, straight alpha

// As in shape.vert: linear scene colours, sRGB-encoded framebuffer.
vec3 linear_to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
  float w = max(floor(a_param.y + 0.5), 1.0);
  vec2 a = a_geom.xy, b = a_geom.zw;
  vec2 d = b - a;
  vec2 normal = abs(d.x) >= abs(d.y) ? vec2(0.0, 1.0) : vec2(1.0, 0.0);
  vec2 p = ((gl_VertexID & 1) != 0 ? b : a) + normal * (u_pass - 0.5 * (w - 1.0)) / u_ppm;
  // A line thinner than this pass goes outside the clip volume: no fragments.
  gl_Position = u_pass < w ? vec4((p - u_center) * u_scale, 0.0, 1.0) : vec4(2.0, 2.0, 0.0, 1.0);
  v_color = vec4(linear_to_srgb(a_color.rgb), a_color.a);
}

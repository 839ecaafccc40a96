#version 330 core
// Screen-space quads in pixels (top-left origin, y down): glyphs, and solid
// rectangles that sample the atlas's white texel.
layout(location = 0) in vec4 a_rect;  // x0, y0, x1, y1 [px]
layout(location = 1) in vec4 a_uv;    // u0, v0, u1, v1 in the atlas
layout(location = 2) in vec4 a_color;

uniform vec2 u_viewport;  // [px]

out vec2 v_uv;
flat out vec4 v_color;  // sRGB-encoded, straight alpha

// As in shape.vert: linear scene colours, sRGB-encoded framebuffer.
vec3 linear_to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
  vec2 t = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  vec2 px = mix(a_rect.xy, a_rect.zw, t);
  v_uv = mix(a_uv.xy, a_uv.zw, t);
  v_color = vec4(linear_to_srgb(a_color.rgb), a_color.a);
  gl_Position = vec4(2.0 * px.x / u_viewport.x - 1.0, 1.0 - 2.0 * px.y / u_viewport.y, 0.0, 1.0);
}

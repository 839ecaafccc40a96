#version 330 core
// The atlas holds coverage in its red channel.
in vec2 v_uv;
flat in vec4 v_color;

uniform sampler2D u_atlas;

out vec4 frag_color;

void main() {
  float coverage = texture(u_atlas, v_uv).r;
  if (coverage <= 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}

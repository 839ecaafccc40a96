#version 330 core
// Coverage from the shape's signed distance [m], converted to pixels and
// ramped over one pixel: anti-aliased edges at any zoom without MSAA.
flat in vec4 v_shape;
flat in vec4 v_color;
in vec2 v_local;

uniform float u_ppm;  // pixels per metre

out vec4 frag_color;

const int kDisc = 0, kCapsule = 1, kBox = 2, kArc = 3, kEllipse = 4;
const int kKind = SHAPE_KIND;  // see shape.vert
const float kTwoPi = 6.28318530718;

float box_distance(vec2 p, vec2 half_size) {
  vec2 q = abs(p) - half_size;
  return length(max(q, 0.0)) + min(max(q.x, q.y), 0.0);
}

// Inigo Quilez's first-order estimate: exact on the curve, good within the
// one-pixel ramp, which is all the coverage needs.
float ellipse_distance(vec2 p, vec2 axes) {
  float k0 = length(p / axes);
  float k1 = length(p / (axes * axes));
  return k1 > 0.0 ? k0 * (k0 - 1.0) / k1 : -min(axes.x, axes.y);
}

// Ring of radius r and width w between two angles, with round caps. A
// negative sweep (a1 < a0) covers the same angles clockwise.
float arc_distance(vec2 p, float r, float w, float a0, float a1) {
  float lo = min(a0, a1);
  float sweep = abs(a1 - a0);
  float ring = abs(length(p) - r) - 0.5 * w;
  if (sweep >= kTwoPi) return ring;
  float rel = mod(atan(p.y, p.x) - lo, kTwoPi);
  if (rel <= sweep) return ring;
  vec2 e0 = r * vec2(cos(lo), sin(lo));
  vec2 e1 = r * vec2(cos(lo + sweep), sin(lo + sweep));
  return min(length(p - e0), length(p - e1)) - 0.5 * w;
}

void main() {
  vec2 p = v_local;
  float d;
  if (kKind == kDisc) {
    d = length(p) - v_shape.x;
    if (v_shape.y > 0.0) d = abs(d) - 0.5 * v_shape.y;
  } else if (kKind == kCapsule) {
    d = length(vec2(max(abs(p.x) - v_shape.x, 0.0), p.y)) - v_shape.y;
  } else if (kKind == kBox) {
    d = box_distance(p, v_shape.xy);
    if (v_shape.z > 0.0) d = abs(d) - 0.5 * v_shape.z;
  } else if (kKind == kEllipse) {
    d = ellipse_distance(p, v_shape.xy);
    if (v_shape.z > 0.0) d = abs(d) - 0.5 * v_shape.z;
  } else {
    d = arc_distance(p, v_shape.x, v_shape.y, v_shape.z, v_shape.w);
  }
  float coverage = 1.0 - smoothstep(-0.5, 0.5, d * u_ppm);
  if (coverage <= 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}

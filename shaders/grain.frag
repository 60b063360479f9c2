// Anti-aliased grain: the shape's signed distance (px, positive inside) gives coverage,
// an inner outline ring and an optional upright dipole-sign marker (+ or -).
in vec2 v_local_px;
flat in vec4 v_fill;
flat in vec4 v_outline;
flat in vec4 v_params;  // outline width (px), marker, marker half length (px), disk radius / circumradius (px)
flat in vec3 v_heading; // heading mark 0/1, direction of vertex 0 (unit, screen)
#ifdef TRIANGLE
in vec3 v_edge_px;
#endif

out vec4 o_color;

// Signed distance to an axis-aligned box of half extents b, negative inside.
float box_distance(vec2 p, vec2 b) {
  vec2 q = abs(p) - b;
  return length(max(q, 0.0)) + min(max(q.x, q.y), 0.0);
}

void main() {
#ifdef DISK
  float radius = length(v_local_px);
  float inside_px = v_params.w - radius;
#endif
#ifdef TRIANGLE
  float inside_px = min(v_edge_px.x, min(v_edge_px.y, v_edge_px.z));
#endif
  float aa = max(fwidth(inside_px), 1e-3);
  float coverage = smoothstep(-0.5 * aa, 0.5 * aa, inside_px);
  if (coverage <= 0.0) discard;
  float outline_px = v_params.x;
  vec4 color = mix(v_outline, v_fill, smoothstep(outline_px - 0.5 * aa, outline_px + 0.5 * aa, inside_px));

  float marker = v_params.y;
  // Distance to the marks (px, negative inside): the dipole sign, upright, and the heading
  // (src/render/vector_ops.cpp draws the same shapes for PDF and SVG).
  float d = 1e6;
  if (marker != 0.0) {
    float half_len = v_params.z;
    float half_thick = max(0.17 * half_len, 0.6);
    d = box_distance(v_local_px, vec2(half_len, half_thick));
    if (marker > 0.0) d = min(d, box_distance(v_local_px, vec2(half_thick, half_len)));
  }
  if (v_heading.x > 0.0) {
    vec2 dir = v_heading.yz;
    vec2 q = vec2(dot(v_local_px, dir), dot(v_local_px, vec2(-dir.y, dir.x)));  // along, across the axis
    float r = v_params.w;
#ifdef DISK
    // A dot on the body +x axis, 0.68 R from the centre, of radius 0.13 R.
    d = min(d, length(q - vec2(0.68 * r, 0.0)) - 0.13 * r);
#endif
#ifdef TRIANGLE
    // A dot toward vertex 0, 0.55 circumradii from the centre.
    d = min(d, length(q - vec2(0.55 * r, 0.0)) - 0.1 * r);
#endif
  }
  if (d < 1e5) {
    float ink = 1.0 - smoothstep(-0.5, 0.5, d);
    // White on dark fills, near-black on light ones (the top of viridis). Alpha too: a
    // marker-only overlay (transparent fill, rgb kept) still shows its sign.
    float luma = dot(v_fill.rgb, vec3(0.299, 0.587, 0.114));
    vec4 sign_color = luma > 0.62 ? vec4(0.12, 0.12, 0.12, 1.0) : vec4(1.0);
    color = mix(color, sign_color, 0.92 * ink);
  }
  o_color = vec4(color.rgb, color.a * coverage);
}

// Distance to the segment (a capsule) gives an anti-aliased edge one pixel wide.
in vec2 v_along_across;
flat in float v_length;
flat in float v_half_width;
flat in vec4 v_color;

out vec4 o_color;

void main() {
  float beyond = max(max(-v_along_across.x, v_along_across.x - v_length), 0.0);
  float dist = length(vec2(beyond, v_along_across.y));
  float coverage = clamp(v_half_width - dist + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}

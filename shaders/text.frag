in vec2 v_uv;
flat in vec4 v_color;
uniform sampler2D u_atlas;  // single channel: glyph coverage
out vec4 o_color;
void main() {
  float coverage = texture(u_atlas, v_uv).r;
  if (coverage <= 0.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}

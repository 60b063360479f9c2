// Instanced glyph quads sampling a coverage atlas (FreeType bitmaps), in canvas pixels.
// The loader prepends "#version 330 core".
uniform vec2 u_canvas_px;

layout(location = 0) in vec4 a_rect_px;  // x0, y0, x1, y1
layout(location = 1) in vec4 a_uv_rect;  // u0, v0, u1, v1 in the atlas
layout(location = 2) in vec4 a_color;    // sRGB, straight alpha

out vec2 v_uv;
flat out vec4 v_color;

void main() {
  vec2 f = vec2((gl_VertexID & 1) == 0 ? 0.0 : 1.0, (gl_VertexID & 2) == 0 ? 0.0 : 1.0);
  v_uv = mix(a_uv_rect.xy, a_uv_rect.zw, f);
  v_color = a_color;
  vec2 p = mix(a_rect_px.xy, a_rect_px.zw, f);
  gl_Position = vec4(p / u_canvas_px * 2.0 - 1.0, 0.0, 1.0);
}

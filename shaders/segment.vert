// Instanced line segments with round caps, in canvas pixels (y down): arena outline,
// contact network, scale bar. The loader prepends "#version 330 core".
uniform vec2 u_canvas_px;

layout(location = 0) in vec4 a_ends;         // x0, y0, x1, y1 (px)
layout(location = 1) in vec4 a_color;        // sRGB, straight alpha
layout(location = 2) in float a_half_width;  // px

out vec2 v_along_across;  // fragment position in the segment frame (px), origin at end 0
flat out float v_length;
flat out float v_half_width;
flat out vec4 v_color;

void main() {
  vec2 p0 = a_ends.xy, p1 = a_ends.zw;
  vec2 dir = p1 - p0;
  float len = length(dir);
  dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-dir.y, dir.x);
  float pad = a_half_width + 1.5;
  float s = (gl_VertexID & 1) == 0 ? -pad : len + pad;
  float t = (gl_VertexID & 2) == 0 ? -pad : pad;
  v_along_across = vec2(s, t);
  v_length = len;
  v_half_width = a_half_width;
  v_color = a_color;
  vec2 p = p0 + dir * s + normal * t;
  gl_Position = vec4(p / u_canvas_px * 2.0 - 1.0, 0.0, 1.0);
}

// Filled triangles with a colour per vertex (backgrounds, arena floor, legend bars), in
// canvas pixels (y down); their edges are smoothed by multisampling.
// The loader prepends "#version 330 core".
uniform vec2 u_canvas_px;

layout(location = 0) in vec2 a_position_px;
layout(location = 1) in vec4 a_color;

out vec4 v_color;

void main() {
  v_color = a_color;
  gl_Position = vec4(a_position_px / u_canvas_px * 2.0 - 1.0, 0.0, 1.0);
}

// Grains as instanced geometry, in canvas pixels (y down). The loader prepends
// "#version 330 core" and the variant: DISK (a quad per grain) or TRIANGLE (a triangle).
uniform vec2 u_canvas_px;  // canvas size in pixels

layout(location = 0) in vec4 a_center_size_angle;  // centre (px), size (px), angle (rad, screen)
layout(location = 1) in vec4 a_fill;               // sRGB, straight alpha
layout(location = 2) in vec4 a_outline;            // sRGB, straight alpha
layout(location = 3) in vec3 a_outline_marker;     // outline width (px), dipole marker -1/0/+1, heading 0/1

out vec2 v_local_px;        // fragment position relative to the centre, in px (y down)
flat out vec4 v_fill;
flat out vec4 v_outline;
flat out vec4 v_params;     // outline width (px), marker, marker half length (px), disk radius (px)
flat out vec3 v_heading;    // heading mark 0/1, direction of vertex 0 (unit, screen)
#ifdef TRIANGLE
out vec3 v_edge_px;         // signed distances to the three edges, positive inside, in px
#endif

const float kAaMarginPx = 1.5;  // geometry grows by this much so the edge ramp is not clipped

vec4 to_clip(vec2 p_px) {
  // Pixel row 0 maps to NDC -1, i.e. to GL row 0: glReadPixels then returns rows top-down.
  return vec4(p_px / u_canvas_px * 2.0 - 1.0, 0.0, 1.0);
}

void main() {
  vec2 center = a_center_size_angle.xy;
  float size = a_center_size_angle.z;  // disk: radius; triangle: circumradius
  float angle = a_center_size_angle.w;
  v_fill = a_fill;
  v_outline = a_outline;
  v_heading = vec3(a_outline_marker.z, cos(angle), sin(angle));
#ifdef DISK
  vec2 corner = vec2((gl_VertexID & 1) == 0 ? -1.0 : 1.0, (gl_VertexID & 2) == 0 ? -1.0 : 1.0);
  v_local_px = corner * (size + kAaMarginPx);
  v_params = vec4(a_outline_marker.xy, 0.38 * size, size);
#endif
#ifdef TRIANGLE
  // Vertex j of the grain lies at angle - 2 pi j / 3 in screen space (the y flip reverses
  // the body's counter-clockwise order); vertex 0 is the body +x axis.
  float inradius = 0.5 * size;
  float grown = 2.0 * (inradius + kAaMarginPx);
  float a = angle - 2.0943951 * float(gl_VertexID);
  v_local_px = grown * vec2(cos(a), sin(a));
  for (int k = 0; k < 3; ++k) {
    float ak = angle - 2.0943951 * float(k);
    v_edge_px[k] = inradius + dot(v_local_px, vec2(cos(ak), sin(ak)));
  }
  v_params = vec4(a_outline_marker.xy, 0.5 * inradius, size);
#endif
  gl_Position = to_clip(center + v_local_px);
}

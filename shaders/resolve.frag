// Multisample resolve: the mean of a pixel's SAMPLES samples (box filter). The loader
// prepends "#version 330 core" and "#define SAMPLES n": with a constant count llvmpipe
// unrolls the loop, and this pass costs far less than glBlitFramebuffer's generic blitter
// (docs/rendering.md, "Speed").
uniform sampler2DMS u_samples_tex;

out vec4 o_color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < SAMPLES; ++i) sum += texelFetch(u_samples_tex, pixel, i);
  o_color = sum * (1.0 / float(SAMPLES));
}

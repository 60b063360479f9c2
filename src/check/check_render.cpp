#include "check/check_render.hpp"

#include "render/scene_layout.hpp"

namespace mg::check {

render::RenderOptions check_render_options() {
  render::RenderOptions o;
  o.color = render::ColorMode::Type;
  o.contacts = false;
  o.dipole_markers = false;  // thin strokes: cosmetic, and redundant with the type colour
  o.scale_bar = false;
  o.legend = false;
  o.arena = true;
  o.title.clear();
  o.caption.clear();
  o.background = render::palette::background();
  return o;
}

double CheckPicture::grain_area_px() const { return 0.25 * units::kPi * px_per_d * px_per_d; }

double check_px_per_d(render::Renderer& r, const State& s, int size) {
  render::DrawList scratch;
  const float side = static_cast<float>(size);
  return render::add_scene(scratch, r.fonts(), s, nullptr, check_render_options(), render::Rect{0, 0, side, side})
      .px_per_d;
}

CheckPicture render_for_check(render::Renderer& r, const State& s, const analysis::Analysis& a) {
  CheckPicture p;
  p.image = r.render(s, &a, check_render_options());
  p.px_per_d = check_px_per_d(r, s, r.width());
  return p;
}

}  // namespace mg::check

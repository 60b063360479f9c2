#include "render/page/state_picture.hpp"

#include "core/error.hpp"
#include "render/page/picture_file.hpp"
#include "render/page/print_fit.hpp"
#include "render/scene_layout.hpp"

namespace mg::render {

namespace {
DrawList state_list(Renderer& renderer, const State& s, const analysis::Analysis& a, const StatePicture& p) {
  if (p.print && p.dpi > 0)
    return print_state(renderer.fonts(), s, &a, p.options, p.width, p.height,
                       PrintSize{p.width / p.dpi * kCmPerInch, p.dpi})
        .list;
  DrawList list;
  add_scene(list, renderer.fonts(), s, &a, p.options,
            Rect{0, 0, static_cast<float>(p.width), static_cast<float>(p.height)});
  return list;
}
}  // namespace

RenderOptions render_options_of(const PictureFlags& flags) {
  RenderOptions opt;
  opt.color = parse_color_mode(flags.color);
  opt.contacts = flags.contacts;
  opt.dipole_markers = flags.markers;
  opt.headings = flags.headings;
  if (flags.transparent) opt.background = with_alpha(palette::background(), 0);
  return opt;
}

std::unique_ptr<Renderer> picture_renderer(int width, int height, int msaa, const std::string& size_text) {
  auto renderer = std::make_unique<Renderer>(width, height, msaa);
  try {
    renderer->reserve_canvas(width, height);
  } catch (const RuntimeFailure& e) {
    throw InputError("--size " + size_text + ": " + e.what());
  }
  return renderer;
}

void write_state_picture(const std::filesystem::path& out, Renderer& renderer, const State& s,
                         const analysis::Analysis& a, const StatePicture& p) {
  const DrawList list = state_list(renderer, s, a, p);
  try {
    write_picture(out, renderer, list, p.width, p.height, p.options.background, PngOptions{p.transparent, false, p.dpi});
  } catch (const RuntimeFailure& e) {
    throw InputError(std::string("--out: ") + e.what());
  }
}

Image state_image(Renderer& renderer, const State& s, const analysis::Analysis& a, const StatePicture& p) {
  return renderer.draw(state_list(renderer, s, a, p), p.width, p.height, p.options.background);
}

}  // namespace mg::render

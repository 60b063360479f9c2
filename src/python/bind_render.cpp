// _render: a state drawn as `magrains render` draws it (render/page/state_picture.hpp), with
// the command's checks and messages, into an RGBA array or a PNG, SVG or PDF file. The GL
// context is made, used and freed in one worker thread, with the GIL released.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "python/bindings.hpp"
#include "python/interruptible.hpp"
#include "render/captions.hpp"
#include "render/page/picture_checks.hpp"
#include "render/page/state_picture.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace mg::python {
namespace {

py::object render_state(const State& s, const std::optional<SceneConfig>& config,
                        const std::optional<std::filesystem::path>& out, const render::PictureFlags& flags,
                        const std::string& size, int msaa, const std::optional<std::string>& title,
                        const std::optional<std::string>& caption, double dpi) {
  // The checks of `magrains render`, in its order, before any drawing.
  render::StatePicture picture;
  picture.options = render::render_options_of(flags);
  std::tie(picture.width, picture.height) = render::parse_size(size);
  if (out) render::check_picture_output(*out);
  render::check_msaa(msaa);
  if (dpi != 0 && !(dpi >= 10 && dpi <= 10000))  // 0: none, the command's default
    throw InputError("--dpi: Value " + short_number_text(dpi) + " not a finite number in range 10 to 10000");
  picture.dpi = dpi;
  picture.transparent = flags.transparent;
  picture.options.title = title ? *title : config ? render::scene_title(*config) : std::string();
  picture.options.caption = caption ? *caption : render::time_caption(s);
  render::Image image = run_interruptible([&](const std::atomic<bool>&) {
    const auto renderer = render::picture_renderer(picture.width, picture.height, msaa, size);
    const analysis::Analysis a = analysis::analyse(s);
    if (out) {
      render::write_state_picture(*out, *renderer, s, a, picture);
      return render::Image();
    }
    return render::state_image(*renderer, s, a, picture);
  });
  if (out) return py::none();
  py::array_t<std::uint8_t> pixels({static_cast<py::ssize_t>(image.height), static_cast<py::ssize_t>(image.width), py::ssize_t{4}});
  std::memcpy(pixels.mutable_data(), image.rgba.data(), image.rgba.size());
  return pixels;
}

}  // namespace

void bind_render(py::module_& m) {
  m.def("_render",
        [](const State& s, const std::optional<SceneConfig>& config, const std::optional<std::filesystem::path>& out,
           const std::string& color, bool contacts, bool markers, bool headings, bool transparent,
           const std::string& size, int msaa, const std::optional<std::string>& title,
           const std::optional<std::string>& caption, double dpi) {
          return render_state(s, config, out, {color, contacts, markers, headings, transparent}, size, msaa, title,
                              caption, dpi);
        },
        "state"_a, "config"_a, "out"_a, "color"_a, "contacts"_a, "markers"_a, "headings"_a, "transparent"_a, "size"_a,
        "msaa"_a, "title"_a, "caption"_a, "dpi"_a);
}

}  // namespace mg::python

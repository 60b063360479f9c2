#include "render_fixture.hpp"

namespace mg::render::testing {
Renderer& shared_renderer() {
  static Renderer renderer(320, 320, 4);
  return renderer;
}
}  // namespace mg::render::testing

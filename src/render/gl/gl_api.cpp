#include "render/gl/gl_api.hpp"

namespace mg::render {

#define MG_GL_DEFINE_POINTER(name) decltype(&::name) name = nullptr;
MG_GL_FUNCTIONS(MG_GL_DEFINE_POINTER)
#undef MG_GL_DEFINE_POINTER

void load_gl_functions(const std::function<void*(const char* name)>& resolve) {
#define MG_GL_LOAD(name) name = reinterpret_cast<decltype(&::name)>(resolve(#name));
  MG_GL_FUNCTIONS(MG_GL_LOAD)
#undef MG_GL_LOAD
}

}  // namespace mg::render

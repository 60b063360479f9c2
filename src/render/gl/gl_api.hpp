#pragma once
// The OpenGL 4.5 core API as the renderer uses it, called through pointers filled at run
// time by the backend that makes the context (gl_context_osmesa.cpp opens libOSMesa at the
// first context): the executable links no GL library, so the commands that do not draw do
// not load Mesa and LLVM (core/shared_library.hpp).
#if defined(__gl_glext_h_) && !defined(GL_GLEXT_PROTOTYPES)
#error "include render/gl/gl_api.hpp before any other GL header: it needs glext.h's prototypes"
#endif
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1  // the prototypes give each pointer its type, below
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <functional>

// Every GL function the renderer calls, once. A call to one missing here names the global
// prototype and fails to link (undefined reference to glFoo): add it here.
#define MG_GL_FUNCTIONS(X) \
  X(glActiveTexture) \
  X(glAttachShader) \
  X(glBindBuffer) \
  X(glBindFramebuffer) \
  X(glBindRenderbuffer) \
  X(glBindTexture) \
  X(glBindVertexArray) \
  X(glBlendFuncSeparate) \
  X(glBufferData) \
  X(glBufferSubData) \
  X(glCheckFramebufferStatus) \
  X(glClear) \
  X(glClearColor) \
  X(glCompileShader) \
  X(glCreateProgram) \
  X(glCreateShader) \
  X(glDeleteBuffers) \
  X(glDeleteFramebuffers) \
  X(glDeleteProgram) \
  X(glDeleteRenderbuffers) \
  X(glDeleteShader) \
  X(glDeleteTextures) \
  X(glDeleteVertexArrays) \
  X(glDisable) \
  X(glDrawArrays) \
  X(glDrawArraysInstanced) \
  X(glEnable) \
  X(glEnableVertexAttribArray) \
  X(glFramebufferRenderbuffer) \
  X(glFramebufferTexture2D) \
  X(glGenBuffers) \
  X(glGenFramebuffers) \
  X(glGenRenderbuffers) \
  X(glGenTextures) \
  X(glGenVertexArrays) \
  X(glGetError) \
  X(glGetIntegerv) \
  X(glGetProgramInfoLog) \
  X(glGetProgramiv) \
  X(glGetShaderInfoLog) \
  X(glGetShaderiv) \
  X(glGetString) \
  X(glGetUniformLocation) \
  X(glLinkProgram) \
  X(glPixelStorei) \
  X(glReadPixels) \
  X(glRenderbufferStorage) \
  X(glScissor) \
  X(glShaderSource) \
  X(glTexImage2D) \
  X(glTexImage2DMultisample) \
  X(glTexParameteri) \
  X(glTexSubImage2D) \
  X(glUniform1i) \
  X(glUniform2fv) \
  X(glUseProgram) \
  X(glVertexAttribDivisor) \
  X(glVertexAttribPointer) \
  X(glViewport)

namespace mg::render {

// One pointer per function, named as the function. An unqualified call glClear(...) in
// namespace mg::render finds this pointer, not the global prototype (lookup stops at the
// innermost scope that declares the name, and finding a variable turns argument-dependent
// lookup off), so the call sites read as plain GL. decltype(&::glClear) does not reference
// the symbol. Null until load_gl_functions().
#define MG_GL_DECLARE_POINTER(name) extern decltype(&::name) name;
MG_GL_FUNCTIONS(MG_GL_DECLARE_POINTER)
#undef MG_GL_DECLARE_POINTER

// Fills every pointer above with resolve("glClear"), ... . `resolve` throws RuntimeFailure
// for a function the library lacks. Called once per process by the backend, before its first
// context is made current (the backend's own once-only initialisation orders it before any
// GL call in any thread).
void load_gl_functions(const std::function<void*(const char* name)>& resolve);

}  // namespace mg::render

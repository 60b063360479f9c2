#pragma once
// The OpenGL 4.5 core API as the renderer uses it. GL entry points are called directly
// (prototypes); the executable links a library that exports them (libOSMesa today, libOpenGL
// with an EGL backend later). Which library made the context is gl_context_*.cpp's business.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

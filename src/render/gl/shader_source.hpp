#pragma once
// Shader sources: a file of shaders/ (embedded at build time) behind a version line and the
// variant's #define lines. GL-free.

#include <string>
#include <vector>

namespace mg::render {

inline constexpr const char* kGlslVersionLine = "#version 330 core\n";

// "#version 330 core\n#define DISK 1\n#line 1\n" + the embedded file `name`; a define
// with a value is written as given ("SAMPLES 4" -> "#define SAMPLES 4"). Throws
// RuntimeFailure when no such file was embedded.
std::string shader_source(const std::string& name, const std::vector<std::string>& defines);

}  // namespace mg::render

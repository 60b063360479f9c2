#pragma once
// Opening a shared library at run time (dlopen), for the heavy optional stacks: OSMesa with
// LLVM, and FFmpeg with its codecs, together some 135 libraries. Linked into the executable
// they are loaded before main() in every invocation, even `magrains --version`; opened here,
// only the commands that draw or film pay for them (docs/rendering.md "Speed" measures both).

#include <string>

namespace mg {

// Opens `soname` (RTLD_NOW | RTLD_LOCAL: every symbol resolved now, none added to the global
// scope) and keeps it open to the end of the process: GL contexts and codecs may live as long,
// and LeakSanitizer names leaks by library, which a closed library loses. Opening an opened
// library again returns the same handle. `package` is the Debian package that installs it,
// named in the error. Throws RuntimeFailure with one line: "cannot load libOSMesa.so.8
// (<dlerror>): install the Debian package libosmesa6", or "reinstall" when the file is there
// but cannot be loaded.
void* open_shared_library(const std::string& soname, const std::string& package);

// The address of `name` in `library` (from open_shared_library). Throws RuntimeFailure:
// "libOSMesa.so.8 has no function OSMesaMakeCurrent: install the Debian package libosmesa6
// (a version that provides it)".
void* shared_library_symbol(void* library, const char* name, const std::string& soname,
                            const std::string& package);

}  // namespace mg

#include "core/shared_library.hpp"

#include <dlfcn.h>

#include "core/error.hpp"

namespace mg {

void* open_shared_library(const std::string& soname, const std::string& package) {
  if (void* handle = dlopen(soname.c_str(), RTLD_NOW | RTLD_LOCAL)) return handle;
  const char* error = dlerror();
  const std::string why = error ? error : "unknown reason";
  // Not found: install. Found but unloadable (a truncated file, a wrong architecture): the
  // package is there and broken, so reinstall.
  const bool missing = why.find("No such file or directory") != std::string::npos;
  throw RuntimeFailure("cannot load " + soname + " (" + why + "): " + (missing ? "install" : "reinstall") +
                       " the Debian package " + package);
}

void* shared_library_symbol(void* library, const char* name, const std::string& soname,
                            const std::string& package) {
  // A function's address is never null: null means not found.
  if (void* address = dlsym(library, name)) return address;
  throw RuntimeFailure(soname + " has no function " + name + ": install the Debian package " +
                       package + " (a version that provides it)");
}

}  // namespace mg

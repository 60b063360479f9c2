# The Python module `magrains` (src/python/, docs/python.md): the C++ extension
# magrains._magrains, a layer above run, render and tools (its include root build/layers/python/
# holds src/python only, so it sees the headers of those layers and no others), and the
# package's pure-Python files beside it. Built when pybind11 and Python's headers are found
# (Debian's pybind11-dev and python3-dev, test packages of scripts/install-deps.sh); the tests
# need it, so a configure with BUILD_TESTING and without them stops, naming the packages.
#
# In the build tree the package is build/python/magrains/ (PYTHONPATH=build/python);
# `cmake --install` puts it in MAGRAINS_PYTHON_INSTALL_DIR under the prefix.
# Not in the sanitizer build: an instrumented extension cannot load into an uninstrumented
# python3 (its tests run in the first pass of `scripts/bootstrap test`).
if(MAGRAINS_SANITIZE)
  return()
endif()
set(MAGRAINS_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and tested with (Debian's, with numpy)")
set(Python_EXECUTABLE ${MAGRAINS_PYTHON})
find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module)
if(Python_Development.Module_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT pybind11_FOUND)
  if(BUILD_TESTING)
    # Indented: CMake prints pre-formatted text as it is, on one line.
    message(FATAL_ERROR " magrains: the tests need the Python module: apt-get install pybind11-dev python3-dev (scripts/install-deps.sh), or configure with -DBUILD_TESTING=OFF")
  endif()
  message(STATUS "magrains: pybind11 or Python's headers not found: the Python module is not built")
  return()
endif()

file(GLOB PYTHON_MODULE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/*.cpp)
# NO_EXTRAS: no link-time optimisation or stripping (the layers it links are plain objects).
pybind11_add_module(magrains_python MODULE NO_EXTRAS ${PYTHON_MODULE_SOURCES})
set(MAGRAINS_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/magrains)
set_target_properties(magrains_python PROPERTIES OUTPUT_NAME _magrains LIBRARY_OUTPUT_DIRECTORY ${MAGRAINS_PYTHON_PACKAGE})
magrains_layer_includes(magrains_python python python)
target_link_libraries(magrains_python PRIVATE magrains_run magrains_render magrains_tools)
target_compile_definitions(magrains_python PRIVATE MAGRAINS_VERSION="${PROJECT_VERSION}")

file(GLOB PYTHON_PACKAGE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/magrains/*.py)
foreach(f ${PYTHON_PACKAGE_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${MAGRAINS_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

# Where Debian's python3 looks: /usr/lib/python3/dist-packages for the prefix /usr,
# PREFIX/lib/python3.X/dist-packages for /usr/local (any other prefix: name it in PYTHONPATH).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(MAGRAINS_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING "Folder of the Python package magrains/, under the install prefix")
install(TARGETS magrains_python LIBRARY DESTINATION ${MAGRAINS_PYTHON_INSTALL_DIR}/magrains)
install(FILES ${PYTHON_PACKAGE_FILES} DESTINATION ${MAGRAINS_PYTHON_INSTALL_DIR}/magrains)

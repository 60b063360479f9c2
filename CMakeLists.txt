cmake_minimum_required(VERSION 3.25)
project(magrains VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MAGRAINS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MAGRAINS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-pdf)

add_compile_options(-Wall -Wextra -Wpedantic)
# Position-independent code everywhere, so that the layers link into the Python module (a
# shared object, src/python/); every target alike, so that they all use core's one
# precompiled header. -fno-semantic-interposition keeps the code that of -fPIE: calls within
# a library are not routed through the PLT.
# Not in the sanitizer build, which builds no Python module (cmake/python.cmake).
if(NOT MAGRAINS_SANITIZE)
  add_compile_options(-fPIC -fno-semantic-interposition)
endif()
if(MAGRAINS_SANITIZE)
  # -O1 with line tables only: sanitizer reports keep file:line, and the build costs half of
  # -O2 -g (the sanitizer pass is the second full build of `scripts/bootstrap test`).
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-O1 -gline-tables-only)
  else()
    add_compile_options(-O1 -g1)
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # Assertions on: the build type defaults to Release, whose -DNDEBUG would switch off the
  # checks inside the headers we use (Box2D's b2Assert, Eigen's index and size checks).
  add_compile_options(-UNDEBUG)
  # Linked as a fixed-address executable: a position-independent one carries a million
  # relative relocations (ASan's metadata of every global), which the loader applies at every
  # start, and the tests start these executables some thousand times (docs/architecture.md).
  add_link_options(-fsanitize=address,undefined -no-pie)
endif()

# Shaders are real files in shaders/, embedded at build time as C++ string literals.
file(GLOB SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_SOURCE_DIR}/shaders/*.frag ${CMAKE_SOURCE_DIR}/shaders/*.geom)
# Configs embedded too: the default scene ships inside the binary.
set(EMBED_FILES ${SHADER_FILES} ${CMAKE_SOURCE_DIR}/configs/default.toml)
set(EMBED_CPP ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
string(REPLACE ";" "|" EMBED_FILES_ARG "${EMBED_FILES}")
add_custom_command(
  OUTPUT ${EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBED_CPP} "-DFILES=${EMBED_FILES_ARG}"
          -P ${CMAKE_SOURCE_DIR}/scripts/embed_files.cmake
  DEPENDS ${EMBED_FILES} ${CMAKE_SOURCE_DIR}/scripts/embed_files.cmake
  COMMENT "Embedding shaders and default config" VERBATIM)

# The standard headers most files include, precompiled once and used by every layer (REUSE_FROM):
# parsed in every file they would cost much of its compile time (docs/architecture.md, "Build
# time"). Each file still includes what it uses; the fuzz build (tests/fuzz) compiles without them.
set(MAGRAINS_PCH_HEADERS <algorithm> <cmath> <cstdint> <filesystem> <functional> <map> <memory>
    <optional> <sstream> <string> <string_view> <vector>)

# One static library per layer (docs/architecture.md). Each links only the layers below it;
# third-party libraries are PRIVATE unless a public header includes theirs. A layer sees the
# headers of the layers it links and no others: its include root is a folder of the build
# tree that holds links to its own src/ folders only (cmake/layers.cmake), so an include that
# runs against the layers fails to compile (tests/layers/).
include(cmake/layers.cmake)

magrains_layer(core FOLDERS core EXTRA_SOURCES ${EMBED_CPP})
target_link_libraries(magrains_core PUBLIC tomlplusplus::tomlplusplus PRIVATE ${CMAKE_DL_LIBS})
magrains_layer(model FOLDERS scene physics analysis io LINKS magrains_core)
target_link_libraries(magrains_model PUBLIC nlohmann_json::nlohmann_json PRIVATE box2d::box2d Eigen3::Eigen)

magrains_layer(run FOLDERS run LINKS magrains_model)
target_link_libraries(magrains_run PRIVATE Threads::Threads)
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/run/run_scene.cpp PROPERTIES
  COMPILE_DEFINITIONS MAGRAINS_VERSION="${PROJECT_VERSION}")

magrains_layer(render FOLDERS render LINKS magrains_model)
target_link_libraries(magrains_render PRIVATE PNG::PNG Freetype::Freetype PkgConfig::CAIRO ${CMAKE_DL_LIBS})
# OSMesa: its headers only. The library is opened at its first use (core/shared_library.hpp):
# linked, its ~135 libraries would load at every start, even `magrains --version`.
target_include_directories(magrains_render SYSTEM PRIVATE
  $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)
# Only a default: the environment variable MAGRAINS_FONT_DIR overrides it at run time.
set(MAGRAINS_FONT_DIR "/usr/share/fonts/truetype/dejavu" CACHE PATH
    "Folder of the DejaVu fonts when the environment variable MAGRAINS_FONT_DIR is not set")
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/render/font_atlas.cpp PROPERTIES
  COMPILE_DEFINITIONS MAGRAINS_DEFAULT_FONT_DIR="${MAGRAINS_FONT_DIR}")

magrains_layer(video FOLDERS video LINKS magrains_render magrains_run)
# FFmpeg: its headers only, opened at run time like OSMesa (src/video/av_api.cpp).
target_include_directories(magrains_video SYSTEM PRIVATE
  $<TARGET_PROPERTY:PkgConfig::FFMPEG,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(magrains_video PRIVATE Threads::Threads ${CMAKE_DL_LIBS})

magrains_layer(tools FOLDERS sweep panel check bench LINKS magrains_render magrains_run)
target_link_libraries(magrains_tools PRIVATE nlohmann_json::nlohmann_json)

# The whole library for the tests and for outside projects that want every layer.
add_library(magrains_all INTERFACE)
target_link_libraries(magrains_all INTERFACE magrains_core magrains_model magrains_run magrains_render
                      magrains_video magrains_tools)
set_target_properties(magrains_all PROPERTIES EXPORT_NAME magrains)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(magrains ${CLI_SOURCES})
magrains_layer_includes(magrains cli cli)
target_link_libraries(magrains PRIVATE magrains_all CLI11::CLI11)
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/cli/main.cpp PROPERTIES
  COMPILE_DEFINITIONS MAGRAINS_VERSION="${PROJECT_VERSION}")
target_precompile_headers(magrains REUSE_FROM magrains_core)

include(cmake/install.cmake)

include(CTest)
include(cmake/python.cmake)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(MAGRAINS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The all-pairs dipole sum vectorises only when its additions may be reordered; the order is
# still fixed at compile time, so results stay bit-for-bit reproducible for a build.
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/physics/magnetic.cpp PROPERTIES
  COMPILE_OPTIONS "-O3;-fno-math-errno;-fassociative-math;-fno-signed-zeros;-fno-trapping-math"
  SKIP_PRECOMPILE_HEADERS ON)  # its own options: a header compiled with others is not used

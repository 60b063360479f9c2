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
  # start, 315 against 148 ms of CPU for `magrains --version`; the tests start these
  # executables some thousand times.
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

# The library holds everything; every folder of src/ but cli/ is one layer of it.
file(GLOB_RECURSE LIB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/src/core/*.cpp ${CMAKE_SOURCE_DIR}/src/scene/*.cpp
     ${CMAKE_SOURCE_DIR}/src/physics/*.cpp ${CMAKE_SOURCE_DIR}/src/analysis/*.cpp
     ${CMAKE_SOURCE_DIR}/src/io/*.cpp ${CMAKE_SOURCE_DIR}/src/render/*.cpp
     ${CMAKE_SOURCE_DIR}/src/video/*.cpp ${CMAKE_SOURCE_DIR}/src/sweep/*.cpp
     ${CMAKE_SOURCE_DIR}/src/check/*.cpp ${CMAKE_SOURCE_DIR}/src/bench/*.cpp
     ${CMAKE_SOURCE_DIR}/src/run/*.cpp ${CMAKE_SOURCE_DIR}/src/panel/*.cpp)
add_library(magrains_lib STATIC ${LIB_SOURCES} ${EMBED_CPP})
# Installed as libmagrains.a, imported by find_package(magrains) as magrains::magrains.
set_target_properties(magrains_lib PROPERTIES OUTPUT_NAME magrains EXPORT_NAME magrains)
target_include_directories(magrains_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/magrains>)
# Only a default: the environment variable MAGRAINS_FONT_DIR overrides it at run time.
set(MAGRAINS_FONT_DIR "/usr/share/fonts/truetype/dejavu" CACHE PATH
    "Folder of the DejaVu fonts when the environment variable MAGRAINS_FONT_DIR is not set")
target_compile_definitions(magrains_lib PRIVATE MAGRAINS_DEFAULT_FONT_DIR="${MAGRAINS_FONT_DIR}")
target_compile_definitions(magrains_lib PUBLIC MAGRAINS_VERSION="${PROJECT_VERSION}")
target_link_libraries(magrains_lib PUBLIC box2d::box2d Eigen3::Eigen tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json PNG::PNG Freetype::Freetype PkgConfig::CAIRO Threads::Threads
  ${CMAKE_DL_LIBS})
# OSMesa and FFmpeg: their headers only. The libraries are opened at their first use
# (src/core/shared_library.hpp): linked, their ~135 libraries cost every invocation of the
# executable 150-200 ms of CPU before main(), even `magrains --version`.
foreach(headers_of PkgConfig::OSMESA PkgConfig::FFMPEG)
  target_include_directories(magrains_lib SYSTEM PUBLIC
    $<TARGET_PROPERTY:${headers_of},INTERFACE_INCLUDE_DIRECTORIES>)
endforeach()

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(magrains ${CLI_SOURCES})
target_link_libraries(magrains PRIVATE magrains_lib CLI11::CLI11)

# The standard headers most files include, precompiled once per target: parsed in every file
# they cost about 1.5 s of its compile time (C++20's <algorithm>, <filesystem>, <sstream>).
# Each file still includes what it uses; the fuzz build (tests/fuzz) compiles without them.
set(MAGRAINS_PCH_HEADERS <algorithm> <cmath> <cstdint> <filesystem> <functional> <map> <memory>
    <optional> <sstream> <string> <string_view> <vector>)
target_precompile_headers(magrains_lib PRIVATE ${MAGRAINS_PCH_HEADERS})
target_precompile_headers(magrains PRIVATE ${MAGRAINS_PCH_HEADERS})

include(cmake/install.cmake)

include(CTest)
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

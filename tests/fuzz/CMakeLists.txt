# libFuzzer targets for the readers. Included only with -DMAGRAINS_FUZZ=ON and
# clang (CC=clang CXX=clang++); scripts/fuzz-smoke.sh builds and runs them.
# Each fuzzer is compiled from the few sources its reader needs, not linked against
# the layers' libraries, so it needs neither Box2D nor OSMesa nor FFmpeg.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MAGRAINS_FUZZ=ON needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

# Only the default scene is embedded: the readers need no shaders.
set(FUZZ_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/fuzz_embedded_files.cpp)
add_custom_command(
  OUTPUT ${FUZZ_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${FUZZ_EMBED_CPP} -DFILES=${CMAKE_SOURCE_DIR}/configs/default.toml
          -P ${CMAKE_SOURCE_DIR}/scripts/embed_files.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/configs/default.toml ${CMAKE_SOURCE_DIR}/scripts/embed_files.cmake
  COMMENT "Embedding the default config for the fuzzers" VERBATIM)

set(FUZZ_CORE_SOURCES
  ${CMAKE_SOURCE_DIR}/src/core/atomic_file.cpp ${CMAKE_SOURCE_DIR}/src/core/embedded.cpp ${CMAKE_SOURCE_DIR}/src/core/error.cpp
  ${CMAKE_SOURCE_DIR}/src/core/fnv_hash.cpp ${CMAKE_SOURCE_DIR}/src/core/number_text.cpp
  ${CMAKE_SOURCE_DIR}/src/core/text_file.cpp ${CMAKE_SOURCE_DIR}/src/core/toml_file.cpp ${CMAKE_SOURCE_DIR}/src/core/toml_schema.cpp
  ${CMAKE_SOURCE_DIR}/src/scene/geometry.cpp ${CMAKE_SOURCE_DIR}/src/scene/limits.cpp ${CMAKE_SOURCE_DIR}/src/scene/state.cpp
  ${CMAKE_SOURCE_DIR}/src/scene/shape.cpp ${FUZZ_EMBED_CPP})
set(FUZZ_FLAGS -O1 -gline-tables-only -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

function(magrains_fuzzer name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp ${ARGN} ${FUZZ_CORE_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE tomlplusplus::tomlplusplus)
endfunction()

magrains_fuzzer(fuzz_config ${CMAKE_SOURCE_DIR}/src/scene/config.cpp ${CMAKE_SOURCE_DIR}/src/scene/grain_types.cpp)
magrains_fuzzer(fuzz_xyz ${CMAKE_SOURCE_DIR}/src/io/xyz.cpp)
magrains_fuzzer(fuzz_sweep ${CMAKE_SOURCE_DIR}/src/sweep/sweep_spec.cpp ${CMAKE_SOURCE_DIR}/src/sweep/sweep_points.cpp
                ${CMAKE_SOURCE_DIR}/src/run/config_hash.cpp ${CMAKE_SOURCE_DIR}/src/scene/config.cpp
                ${CMAKE_SOURCE_DIR}/src/scene/grain_types.cpp
                ${CMAKE_SOURCE_DIR}/src/scene/placement.cpp ${CMAKE_SOURCE_DIR}/src/core/rng.cpp)
add_custom_target(fuzzers DEPENDS fuzz_config fuzz_xyz fuzz_sweep)

# `cmake --install build --prefix PREFIX`: the magrains executable, one static library per
# layer (libmagrains_core.a, _model, _run, _render, _video, _tools), their public headers
# (PREFIX/include/magrains/<folder>/...) and a CMake package. An outside project says
# find_package(magrains COMPONENTS run) and links magrains::run (then only Box2D, Eigen,
# toml++ and nlohmann_json are looked for), or find_package(magrains) and links
# magrains::magrains, every layer (then also libpng, FreeType, Cairo).
include(CMakePackageConfigHelpers)

# The layers' own headers, left out of the installed package: GL and FFmpeg entry points and
# Box2D's timers, which no outside code may call (paths under src/).
set(MAGRAINS_INTERNAL_HEADERS render/gl/gl_api.hpp render/gl/gl_context.hpp render/gl/shader_program.hpp
    render/gl/shader_source.hpp video/av_api.hpp video/av_error.hpp physics/box2d_timers.hpp)

install(TARGETS magrains RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
get_property(layers GLOBAL PROPERTY MAGRAINS_LAYERS)
set(layer_targets "")
foreach(layer ${layers})
  list(APPEND layer_targets magrains_${layer})
  get_property(folders GLOBAL PROPERTY MAGRAINS_LAYER_FOLDERS_${layer})
  foreach(folder ${folders})
    set(excludes "")
    foreach(h ${MAGRAINS_INTERNAL_HEADERS})
      string(REGEX MATCH "^${folder}/(.*)$" m ${h})
      if(m)
        list(APPEND excludes PATTERN "${CMAKE_MATCH_1}" EXCLUDE)
      endif()
    endforeach()
    install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/magrains/${folder}
            FILES_MATCHING PATTERN "*.hpp" ${excludes})
  endforeach()
endforeach()
install(TARGETS ${layer_targets} magrains_all EXPORT magrainsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

set(MAGRAINS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/magrains)
install(EXPORT magrainsTargets NAMESPACE magrains:: DESTINATION ${MAGRAINS_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/magrainsConfig.cmake.in
  ${CMAKE_BINARY_DIR}/magrainsConfig.cmake INSTALL_DESTINATION ${MAGRAINS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/magrainsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/magrainsConfig.cmake ${CMAKE_BINARY_DIR}/magrainsConfigVersion.cmake
        DESTINATION ${MAGRAINS_CMAKE_DIR})

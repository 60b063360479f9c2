# `cmake --install build --prefix PREFIX`: the magrains executable, libmagrains.a, the
# library's headers (PREFIX/include/magrains/<layer>/*.hpp) and a CMake package, so that an
# outside project says find_package(magrains) and links magrains::magrains.
include(CMakePackageConfigHelpers)

install(TARGETS magrains RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS magrains_lib EXPORT magrainsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Every layer of the library but the command line (src/cli is the executable's own).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/magrains
        FILES_MATCHING PATTERN "*.hpp" PATTERN "cli" EXCLUDE)

set(MAGRAINS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/magrains)
install(EXPORT magrainsTargets NAMESPACE magrains:: DESTINATION ${MAGRAINS_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/magrainsConfig.cmake.in
  ${CMAKE_BINARY_DIR}/magrainsConfig.cmake INSTALL_DESTINATION ${MAGRAINS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/magrainsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/magrainsConfig.cmake ${CMAKE_BINARY_DIR}/magrainsConfigVersion.cmake
        DESTINATION ${MAGRAINS_CMAKE_DIR})

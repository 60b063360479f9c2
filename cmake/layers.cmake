# magrains_layer(NAME FOLDERS f... [LINKS lib...] [EXTRA_SOURCES src...]): the static library
# magrains_NAME from the sources of src/<f>/ (subfolders included), linking the layers LINKS
# (PUBLIC: the layers' headers include theirs). Its include root is build/layers/NAME/, which
# holds one symbolic link per folder (build/layers/NAME/<f> -> src/<f>): a file of this layer
# or of a layer above it writes #include "<f>/x.hpp" as before, and a header of a layer it
# does not link is not found. Installed as libmagrains_NAME.a, imported as magrains::NAME.
#
# Headers named in MAGRAINS_INTERNAL_HEADERS (paths under src/) are the layer's own: the
# build tree's tests may include them, the installed package leaves them out.
set(MAGRAINS_LAYER_ROOT ${CMAKE_BINARY_DIR}/layers)

function(magrains_layer_includes target name)  # folders in ARGN
  foreach(folder ${ARGN})
    file(MAKE_DIRECTORY ${MAGRAINS_LAYER_ROOT}/${name})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${folder} ${MAGRAINS_LAYER_ROOT}/${name}/${folder} SYMBOLIC)
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE ${MAGRAINS_LAYER_ROOT}/${name})
  else()
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${MAGRAINS_LAYER_ROOT}/${name}>
                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/magrains>)
  endif()
endfunction()

function(magrains_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 L "" "" "FOLDERS;LINKS;EXTRA_SOURCES")
  set(sources ${L_EXTRA_SOURCES})
  foreach(folder ${L_FOLDERS})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${folder}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  set(target magrains_${name})
  add_library(${target} STATIC ${sources})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME magrains_${name} EXPORT_NAME ${name})
  magrains_layer_includes(${target} ${name} ${L_FOLDERS})
  target_link_libraries(${target} PUBLIC ${L_LINKS})
  if(name STREQUAL "core")
    target_precompile_headers(${target} PRIVATE ${MAGRAINS_PCH_HEADERS})
  else()
    target_precompile_headers(${target} REUSE_FROM magrains_core)
  endif()
  set_property(GLOBAL APPEND PROPERTY MAGRAINS_LAYERS ${name})
  set_property(GLOBAL PROPERTY MAGRAINS_LAYER_FOLDERS_${name} ${L_FOLDERS})
endfunction()

find_package(GTest REQUIRED)
include(GoogleTest)
# One test executable per folder of tests/ keeps GL-free tests apart from GL ones.
file(GLOB UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${UNIT_TESTS})
target_link_libraries(unit_tests PRIVATE magrains_all GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE
  MAGRAINS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MAGRAINS_BINARY="$<TARGET_FILE:magrains>")
add_dependencies(unit_tests magrains)
# GoogleTest's header costs as much as the standard ones (CMakeLists.txt): both precompiled.
target_precompile_headers(unit_tests PRIVATE <gtest/gtest.h> ${MAGRAINS_PCH_HEADERS})
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

file(GLOB GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
if(GL_TESTS)
  add_executable(gl_tests ${GL_TESTS})
  target_link_libraries(gl_tests PRIVATE magrains_all GTest::gtest_main)
  target_compile_definitions(gl_tests PRIVATE
    MAGRAINS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MAGRAINS_BINARY="$<TARGET_FILE:magrains>")
  add_dependencies(gl_tests magrains)
  target_precompile_headers(gl_tests PRIVATE <gtest/gtest.h> ${MAGRAINS_PCH_HEADERS})
  gtest_discover_tests(gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# The layers of cmake/layers.cmake, enforced by the build.
add_subdirectory(layers)

# The Python module (cmake/python.cmake): pytest against the command line, label python.
add_subdirectory(python)

# The project's own golden scenes (docs/check.md): every mixture with both friction models.
add_test(NAME golden_scenes COMMAND magrains check ${CMAKE_SOURCE_DIR}/tests/golden/scenes --out ${CMAKE_BINARY_DIR}/golden-check --quiet)

# The bad-input suite (scripts/bad-inputs.sh, docs/bad-inputs.md, which counts them): hostile inputs on
# the real binary, each asserting the exit status, one line naming the culprit and the files
# left. As root it also mounts small tmpfs (read-only, full disk).
# Two shards (every other case), so that ctest -j2 runs them side by side: alone, the suite was
# the critical path of the whole test run.
foreach(shard 1 2)
  add_test(NAME bad_inputs_${shard}of2
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/bad-inputs.sh --check --shard ${shard}/2 $<TARGET_FILE:magrains>)
  set_tests_properties(bad_inputs_${shard}of2 PROPERTIES LABELS bad_inputs TIMEOUT 900 COST 200)
endforeach()

# scripts/slurm-sweep.sbatch under a real single-node Slurm (tests/slurm/; needs root and
# slurm-wlm, munge: scripts/install-deps.sh); most of its time is spent waiting for the jobs.
add_test(NAME slurm_sweep COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/slurm_sweep_test.sh
         $<TARGET_FILE:magrains> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES LABELS slurm TIMEOUT 300)

# The output files read by readers other than the project's own (tests/formats/): ASE for
# the XYZ states, jsonschema for summary.json, Python's csv module for the sweep tables.
# Debian's python3-ase and python3-jsonschema are installed for Debian's python3.
set(MAGRAINS_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with ASE and jsonschema, for tests/formats")
add_executable(xyz_dump ${CMAKE_CURRENT_SOURCE_DIR}/formats/xyz_dump.cpp)
target_link_libraries(xyz_dump PRIVATE magrains_all)
add_test(NAME formats_xyz_ase COMMAND ${MAGRAINS_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/formats/xyz_ase_test.py
         $<TARGET_FILE:magrains> $<TARGET_FILE:xyz_dump> ${CMAKE_CURRENT_BINARY_DIR}/formats-xyz)
set_tests_properties(formats_xyz_ase PROPERTIES LABELS formats TIMEOUT 300)
add_test(NAME formats_summary_schema COMMAND ${MAGRAINS_TEST_PYTHON}
         ${CMAKE_CURRENT_SOURCE_DIR}/formats/summary_schema_test.py $<TARGET_FILE:magrains> ${CMAKE_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/formats-schema)
add_test(NAME formats_sweep_csv COMMAND ${MAGRAINS_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/formats/sweep_csv_test.py
         $<TARGET_FILE:magrains> ${CMAKE_CURRENT_BINARY_DIR}/formats-csv)
set_tests_properties(formats_summary_schema formats_sweep_csv PROPERTIES LABELS formats TIMEOUT 300)

# cmake --install and an outside project built against the installed package (tests/install/).
add_test(NAME install_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
         ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(install_package PROPERTIES LABELS install TIMEOUT 600)

# The distribution comparison with the authors' program: its converter, analysis and test.
add_test(NAME authors_compare_script
         COMMAND ${MAGRAINS_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/authors_compare_test.py $<TARGET_FILE:magrains>
                 ${CMAKE_SOURCE_DIR}/scripts)
# The paper's claims checked on a sweep (scripts/paper-claims.py): its collection and verdicts.
add_test(NAME paper_claims_script
         COMMAND ${MAGRAINS_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/paper_claims_test.py ${CMAKE_SOURCE_DIR}/scripts)
# scripts/slurm-sweep.sbatch exits with the sweep's own status, also when signals interrupt its wait.
add_test(NAME slurm_sbatch_status
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/slurm_sbatch_status_test.sh ${CMAKE_SOURCE_DIR})
# media/ is what the current build makes (scripts/remake-media.py; docs/figures.md).
add_executable(image_diff ${CMAKE_CURRENT_SOURCE_DIR}/media/image_diff.cpp)
target_link_libraries(image_diff PRIVATE magrains_all)
add_test(NAME media_fresh
         COMMAND ${MAGRAINS_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/media/media_fresh_test.py
                 $<TARGET_FILE:magrains> $<TARGET_FILE:image_diff> ${CMAKE_SOURCE_DIR})
set_tests_properties(media_fresh PROPERTIES LABELS media TIMEOUT 900)

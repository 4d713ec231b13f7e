# One GoogleTest executable for the whole suite; tests mirror the source folders.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
# The ground truth's brute-force oracle and its adversarial scene families.
list(APPEND support_sources ${CMAKE_CURRENT_SOURCE_DIR}/reference/oracle.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/reference/oracle_check.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/reference/scene_families.cpp
     # The fuzz tests' mutators and campaign runner.
     ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/mutator.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/gltf_mutator.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_campaign.cpp)
add_executable(oitref_tests ${test_sources} ${support_sources})
target_include_directories(oitref_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(oitref_tests PRIVATE oitref_app oitref_oit oitref_scenes oitref_reference
                      PkgConfig::OpenImageIO
                      GTest::gtest_main
                      oitref_warnings)
# Debian's python3 (the one its python3-skimage and python3-jsonschema install into), for the
# tests that check oitref against independent Python code; not a python3 earlier on PATH.
find_program(OITREF_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT OITREF_PYTHON)
    set(OITREF_PYTHON python3)
endif()
target_compile_definitions(oitref_tests PRIVATE
    OITREF_BINARY="$<TARGET_FILE:oitref>"
    OITREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OITREF_PYTHON="${OITREF_PYTHON}")
# What nearly every test file parses, precompiled once: a fifth less compile time for the suite
# (205 -> 164 s of CPU in Release), in the Release and ASan builds of a CI run alike.
target_precompile_headers(oitref_tests PRIVATE <gtest/gtest.h> <glm/glm.hpp> <filesystem>
                          <string> <vector>)
add_dependencies(oitref_tests oitref)
gtest_discover_tests(oitref_tests DISCOVERY_TIMEOUT 60)

# The contended-mode tests (Contended.* in oit/abuffer_test.cpp) alone, for the
# ThreadSanitizer run (tools/run-tsan.sh): that build then compiles only what they need.
add_executable(oitref_contended_tests EXCLUDE_FROM_ALL oit/abuffer_test.cpp)
target_include_directories(oitref_contended_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(oitref_contended_tests PRIVATE oitref_oit oitref_scenes GTest::gtest_main
                      oitref_warnings)

add_subdirectory(consumer)

# The results document of `validate --json/--csv` against its schema and its printed table.
add_test(NAME Results.JsonFollowsTheSchemaTheTableAndTheCsv
    COMMAND ${OITREF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/app/results_test.py $<TARGET_FILE:oitref>
            ${PROJECT_SOURCE_DIR}/app/results.schema.json ${CMAKE_CURRENT_BINARY_DIR}/results-work)

# `oitref report` in a headless Chromium (tools/run-tests.sh installs it); skipped (exit 77) only
# when no browser could be installed.
add_test(NAME Report.LoadsInABrowserWithEveryImageAndPlotPoint
    COMMAND ${OITREF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/app/report_browser_test.py
            $<TARGET_FILE:oitref> ${CMAKE_CURRENT_BINARY_DIR}/report-work)
set_tests_properties(Report.LoadsInABrowserWithEveryImageAndPlotPoint PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300)

# `oitref sweep`: one machine, shards under GNU parallel, a shard killed and run again.
add_test(NAME Sweep.ShardsMergeToTheSingleMachineRun
    COMMAND ${OITREF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/app/sweep_test.py $<TARGET_FILE:oitref>
            ${PROJECT_SOURCE_DIR}/app/results.schema.json ${CMAKE_CURRENT_BINARY_DIR}/sweep-work)
set_tests_properties(Sweep.ShardsMergeToTheSingleMachineRun PROPERTIES TIMEOUT 300)
# The longest tests (tens of validate runs each, a minute under the sanitizers) start first, so
# that a parallel ctest does not end on them alone.
set_tests_properties(Results.JsonFollowsTheSchemaTheTableAndTheCsv
                     Report.LoadsInABrowserWithEveryImageAndPlotPoint
                     Sweep.ShardsMergeToTheSingleMachineRun PROPERTIES COST 1000)

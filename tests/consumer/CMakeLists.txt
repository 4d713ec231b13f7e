# Proves the installed package works: installs this build into a temporary prefix, then
# configures, builds and runs a tiny outside project that uses find_package(oitref).
add_test(NAME InstalledPackage.ConsumerBuildsAndRenders
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/project ${CMAKE_CURRENT_BINARY_DIR}/work
            "${CMAKE_CXX_COMPILER}" "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(InstalledPackage.ConsumerBuildsAndRenders PROPERTIES TIMEOUT 600)

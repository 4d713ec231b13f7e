# `cmake --install` puts the libraries, their headers and a CMake package config under the
# prefix, so that another project can find_package(oitref) and link oitref::oit (the
# rasterizer and the strategies) and oitref::reference (the Embree ground truth).
include(CMakePackageConfigHelpers)

set(oitref_libraries oitref_shading oitref_raster oitref_oit oitref_scenes oitref_reference)
foreach(lib ${oitref_libraries})
    string(REPLACE "oitref_" "" short ${lib})
    set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${oitref_libraries} oitref_warnings oitref_opt
        EXPORT oitrefTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oitref)
install(EXPORT oitrefTargets NAMESPACE oitref:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/oitref)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/oitrefConfig.cmake.in
    ${PROJECT_BINARY_DIR}/oitrefConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/oitref)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/oitrefConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/oitrefConfig.cmake ${PROJECT_BINARY_DIR}/oitrefConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/oitref)

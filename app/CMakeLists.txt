# The `oitref` command line. Its commands live in a library so that the tests can run them.
add_library(oitref_app STATIC atomic_file.cpp bitmap_font.cpp build_info.cpp compare_command.cpp composite_command.cpp
    command_common.cpp debug_pixel.cpp deep_compare.cpp deep_image.cpp exit_status.cpp export_command.cpp flip.cpp foreign_image.cpp heat_map.cpp image_comparison.cpp image_filter.cpp
    image_io.cpp list_command.cpp output_channels.cpp perceptual.cpp progress_bar.cpp render_command.cpp report_assets.cpp
    report_command.cpp results_document.cpp sha256.cpp ssim.cpp staged_output.cpp stats_json.cpp svg_plot.cpp sweep_command.cpp sweep_folder.cpp sweep_manifest.cpp outside_image.cpp validate_command.cpp validate_tables.cpp
    validate_results.cpp verdict.cpp)
target_include_directories(oitref_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(oitref_app
    PUBLIC oitref_oit oitref_scenes oitref_reference nlohmann_json::nlohmann_json
    PRIVATE PkgConfig::OpenImageIO oitref_warnings oitref_opt)
target_compile_definitions(oitref_app PRIVATE
    OITREF_VERSION="${PROJECT_VERSION}" OITREF_BUILD_TYPE="$<CONFIG>"
    OITREF_ARCH_FLAGS="${OITREF_MARCH}")

add_executable(oitref main.cpp)
target_link_libraries(oitref PRIVATE oitref_app CLI11::CLI11 oitref_warnings oitref_opt)
install(TARGETS oitref RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

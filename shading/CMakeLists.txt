# Materials, lights, textures, the storage formats' conversions and the fragment callbacks.
add_library(oitref_shading STATIC formats.cpp light_grid.cpp materials.cpp texture.cpp)
add_library(oitref::shading ALIAS oitref_shading)
target_include_directories(oitref_shading PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/oitref>)
target_link_libraries(oitref_shading PUBLIC glm::glm PRIVATE oitref_warnings oitref_opt)
install(FILES alpha_program.h formats.h fragment.h light_grid.h lighting-inl.h lighting.h lights.h material.h quad.h texture.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oitref/shading)

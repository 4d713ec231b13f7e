# Compositing operators, the strategy interface, the strategies and their registry, the renderer.
add_library(oitref_oit STATIC
    abuffer_storage.cpp abuffer_strategy.cpp additive_blend.cpp blend_unsorted.cpp dual_peel.cpp
    framebuffer_blend.cpp multi_pass.cpp multiplicative_blend.cpp opaque.cpp peel.cpp pixel_probe.cpp
    registry.cpp renderer.cpp sorted_blend.cpp strategy.cpp wboit.cpp)
add_library(oitref::oit ALIAS oitref_oit)
target_link_libraries(oitref_oit PUBLIC oitref_raster PRIVATE oitref_warnings oitref_opt)
install(FILES abuffer_insert.h abuffer_storage.h abuffer_strategy.h additive_blend.h blend_unsorted.h
        compositing.h dual_peel.h framebuffer_blend.h multi_pass.h multiplicative_blend.h opaque.h
        peel.h
        pixel_probe.h registry.h renderer.h sorted_blend.h strategy.h wboit.h wboit_weights.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oitref/oit)

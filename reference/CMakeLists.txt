# The ground truth: Embree all-hits reference renderer.
find_package(embree 3 CONFIG REQUIRED)
add_library(oitref_reference STATIC cover.cpp edge_ambiguity.cpp embree_scene.cpp
            reference_renderer.cpp)
add_library(oitref::reference ALIAS oitref_reference)
target_link_libraries(oitref_reference PUBLIC oitref_raster PRIVATE embree TBB::tbb oitref_warnings oitref_opt)
install(FILES cover.h edge_ambiguity.h embree_scene.h reference_renderer.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oitref/reference)

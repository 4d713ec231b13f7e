# The scene description, its JSON loader, mesh import through Assimp, built-in generators.
add_library(oitref_scenes STATIC scene.cpp)
add_library(oitref::scenes ALIAS oitref_scenes)
target_link_libraries(oitref_scenes PUBLIC oitref_raster PRIVATE oitref_warnings oitref_opt)

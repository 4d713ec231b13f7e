# The scene description, its JSON loader (one reader per kind: camera, materials, lights,
# generators), mesh import through Assimp, built-in generators.
add_library(oitref_scenes STATIC
    builtin_scenes.cpp camera_reader.cpp generator_reader.cpp generators.cpp input_file.cpp
    json_parse.cpp json_reader.cpp light_reader.cpp material_reader.cpp memory_budget.cpp mesh_check.cpp
    mesh_header.cpp mesh_import.cpp assimp_file.cpp scene.cpp frame_description.cpp
    gltf_file.cpp gltf_data.cpp gltf_assimp_match.cpp gltf_textures.cpp gltf_scene.cpp
    gltf_writer.cpp image_file.cpp texture_file.cpp texture_generators.cpp scene_assembly.cpp
    scene_file.cpp scene_loader.cpp scene_parameters.cpp)
add_library(oitref::scenes ALIAS oitref_scenes)
target_link_libraries(oitref_scenes
    PUBLIC oitref_raster
    PRIVATE PkgConfig::OpenImageIO assimp::assimp nlohmann_json::nlohmann_json oitref_warnings oitref_opt)
# Where sceneDirectory() looks after $OITREF_SCENE_DIR: this folder while it exists (a build
# never reads an older installed copy), else the installed copy.
target_compile_definitions(oitref_scenes PRIVATE
    OITREF_INSTALL_SCENE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/oitref/scenes"
    OITREF_SOURCE_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")

install(FILES scene.h scene_error.h scene_loader.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oitref/scenes)
file(GLOB scene_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.json)
install(FILES ${scene_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/oitref/scenes)
install(DIRECTORY meshes DESTINATION ${CMAKE_INSTALL_DATADIR}/oitref/scenes)

# The llvmpipe peer: a GL 4.5 program of its own, built by bench/compare_llvmpipe.sh and
# bench/llvmpipe_textured.sh only. The main build and the tests never need OpenGL.
cmake_minimum_required(VERSION 3.20)
project(oitref_llvmpipe_peer CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(OpenEXR CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_executable(llvmpipe_peer llvmpipe_peer.cpp egl_context.cpp gl_frame.cpp gl_util.cpp
               gl_workloads.cpp)
target_compile_options(llvmpipe_peer PRIVATE -Wall -Wextra)
target_link_libraries(llvmpipe_peer PRIVATE OpenGL::OpenGL OpenGL::EGL OpenEXR::OpenEXR
                      nlohmann_json::nlohmann_json PkgConfig::OpenImageIO)

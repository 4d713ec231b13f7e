# The llvmpipe peer benchmark: a GL 4.5 program of its own, built by bench/compare_llvmpipe.sh
# only. The main build and the tests never need OpenGL.
cmake_minimum_required(VERSION 3.20)
project(oitref_llvmpipe_peer CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(OpenEXR CONFIG REQUIRED)
add_executable(llvmpipe_peer llvmpipe_peer.cpp egl_context.cpp gl_util.cpp gl_workloads.cpp)
target_compile_options(llvmpipe_peer PRIVATE -Wall -Wextra)
target_link_libraries(llvmpipe_peer PRIVATE OpenGL::OpenGL OpenGL::EGL OpenEXR::OpenEXR)

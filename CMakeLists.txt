cmake_minimum_required(VERSION 3.25)
project(oitref VERSION 0.1.0 DESCRIPTION "CPU reference implementation of order-independent transparency"
        LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(OITREF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OITREF_BUILD_BENCH "Build the Google Benchmark programs" ON)

include(GNUInstallDirs)
include(cmake/Flags.cmake)

find_package(glm CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
# Debian 12's OpenImageIO CMake config names /usr/include/opencv4 even without OpenCV installed,
# which CMake rejects; its pkg-config file is correct.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(assimp CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(shading)
add_subdirectory(raster)
add_subdirectory(oit)
add_subdirectory(scenes)
add_subdirectory(reference)
add_subdirectory(app)

if(OITREF_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(OITREF_BUILD_BENCH)
    add_subdirectory(bench)
endif()

include(cmake/Install.cmake)

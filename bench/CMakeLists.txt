# Google Benchmark programs. Run with --benchmark_format=json for machine-readable results;
# bench/RESULTS.md keeps the latest figures.
find_package(benchmark CONFIG REQUIRED)
find_package(Threads REQUIRED)
add_executable(raster_bench raster_bench.cpp)
target_include_directories(raster_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(raster_bench PRIVATE oitref_oit oitref_scenes benchmark::benchmark
                      oitref_warnings oitref_opt)

add_executable(reference_bench reference_bench.cpp)
target_include_directories(reference_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(reference_bench PRIVATE oitref_reference oitref_scenes benchmark::benchmark
                      oitref_warnings oitref_opt)

add_executable(abuffer_bench abuffer_bench.cpp)
target_include_directories(abuffer_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(abuffer_bench PRIVATE oitref_oit oitref_scenes benchmark::benchmark
                      oitref_warnings oitref_opt)

add_executable(light_bench light_bench.cpp)
target_include_directories(light_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(light_bench PRIVATE oitref_oit oitref_scenes benchmark::benchmark
                      oitref_warnings oitref_opt)

add_executable(metrics_bench metrics_bench.cpp)
target_include_directories(metrics_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(metrics_bench PRIVATE oitref_app benchmark::benchmark oitref_warnings
                      oitref_opt)

add_executable(json_bench json_bench.cpp)
target_include_directories(json_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(json_bench PRIVATE oitref_scenes benchmark::benchmark nlohmann_json::nlohmann_json
                      oitref_warnings oitref_opt)

add_executable(classic_bench classic_bench.cpp)
target_include_directories(classic_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(classic_bench PRIVATE oitref_oit oitref_scenes benchmark::benchmark
                      oitref_warnings oitref_opt)

# Not a Google Benchmark program: oitref's side of bench/compare_llvmpipe.sh, with the command
# line of the GL peer in bench/peers/llvmpipe.
add_executable(peer_workloads peer_workloads.cpp)
target_include_directories(peer_workloads PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(peer_workloads PRIVATE oitref_app oitref_oit oitref_scenes CLI11::CLI11
                      oitref_warnings oitref_opt)

# Not a Google Benchmark program: the machine's clock, float throughput and bandwidth, the floors
# bench/profile_workloads.py states each workload's time against.
add_executable(machine_limits machine_limits.cpp)
target_link_libraries(machine_limits PRIVATE CLI11::CLI11 Threads::Threads oitref_warnings
                      oitref_opt)

# Benchmarks (Google Benchmark). Results of record live in bench/results/.
add_executable(scout_bench kernels_bench.cpp)
target_link_libraries(scout_bench PRIVATE scout_io benchmark::benchmark scout_flags)
target_compile_definitions(scout_bench PRIVATE SCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(scout_grid_bench grid_bench.cpp)
target_link_libraries(scout_grid_bench PRIVATE scout_core benchmark::benchmark scout_flags)
add_executable(scout_protocol_bench protocol_bench.cpp)
target_link_libraries(scout_protocol_bench PRIVATE scout_eval benchmark::benchmark scout_flags)
target_compile_definitions(scout_protocol_bench PRIVATE SCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

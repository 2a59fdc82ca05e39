# Planner benchmark: generated cluttered scenes (20 objects with towers), prints a Markdown table.
add_executable(sec_bench_planner bench_planner.cpp)
target_link_libraries(sec_bench_planner PRIVATE opencv_sec)
target_compile_definitions(sec_bench_planner PRIVATE SEC_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data/sec")

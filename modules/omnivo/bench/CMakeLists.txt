# Benchmark programs of cv::omnivo; each prints a Markdown table quoted in the module README.
add_executable(omnivo_render_bench omnivo_render_bench.cpp)
target_link_libraries(omnivo_render_bench PRIVATE opencv_omnivo)
add_executable(omnivo_vo_memory omnivo_vo_memory.cpp)
target_link_libraries(omnivo_vo_memory PRIVATE opencv_omnivo)

# Benchmark programs of cv::omnisim; each prints a Markdown table quoted in the module README.
add_executable(omnivo_render_bench omnivo_render_bench.cpp)
target_link_libraries(omnivo_render_bench PRIVATE opencv_omnisim robovision_common)

# WheelPi (issue #13): the wheeled robot. rv_wheelpi (ROS-free library: pipeline, config, simulator, closed loop),
# the wheelpi program, its tests (CTest labels apps, wheelpi) and bench/wheelpi_bench (the README's table).
add_library(rv_wheelpi STATIC src/pipeline.cpp src/config.cpp src/simulator.cpp src/closed_loop.cpp
            src/standstill.cpp src/stops.cpp)
target_include_directories(rv_wheelpi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rv_wheelpi PUBLIC rv_apps_common opencv_omnivio opencv_omnisim opencv_omnidata opencv_omnicam
                      opencv_omnieval opencv_core)
target_compile_options(rv_wheelpi PRIVATE -Wall -Wextra)

add_executable(wheelpi src/wheelpi_main.cpp)
target_link_libraries(wheelpi PRIVATE rv_wheelpi rv_apps_common robovision_common)
target_compile_options(wheelpi PRIVATE -Wall -Wextra)

if(BUILD_BENCH)
  add_executable(wheelpi_bench ${PROJECT_SOURCE_DIR}/bench/wheelpi_bench.cpp)
  target_link_libraries(wheelpi_bench PRIVATE rv_wheelpi robovision_common)
  target_compile_options(wheelpi_bench PRIVATE -Wall -Wextra)
endif()

if(BUILD_TESTS)
  add_subdirectory(test)
endif()

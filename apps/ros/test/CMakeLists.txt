# Tests of the ROS nodes (label ros). Plain unit tests of the bridge need no master; the node tests run under
# the fixture ros_master (ros_fixture.sh: a private rosmaster on 127.0.0.1, free port, stopped by pid) on a
# short sequence the fixture ros_sequence renders with omni_sim.
set(state ${CMAKE_CURRENT_BINARY_DIR}/master)
set(fixture sh ${CMAKE_CURRENT_SOURCE_DIR}/ros_fixture.sh)
set_property(DIRECTORY APPEND PROPERTY LABELS ros)

add_executable(test_rv_ros_bridge test_main.cpp test_bridge.cpp test_sensor_sync.cpp)
target_link_libraries(test_rv_ros_bridge PRIVATE rv_ros_bridge opencv_ts)
gtest_discover_tests(test_rv_ros_bridge DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT ${RV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS "ros;accuracy")

add_library(rv_ros_test_support STATIC ros_test_support.cpp)
target_include_directories(rv_ros_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rv_ros_test_support PUBLIC rv_ros_bridge)

add_test(NAME ros_master_start COMMAND ${fixture} start ${state})
add_test(NAME ros_master_stop COMMAND ${fixture} stop ${state})
set_tests_properties(ros_master_start PROPERTIES FIXTURES_SETUP ros_master LABELS ros)
set_tests_properties(ros_master_stop PROPERTIES FIXTURES_CLEANUP ros_master LABELS ros)

# rv_ros_test(<name> <fixtures> <command...>): runs the command under the master fixture.
function(rv_ros_test name fixtures)
  add_test(NAME ${name} COMMAND ${fixture} run ${state} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS ros FIXTURES_REQUIRED "ros_master;${fixtures}" TIMEOUT 120)
endfunction()

# Node exit codes on bad input (one line on stderr).
set(expect ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
rv_ros_test(ros_player_bad_folder "" ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:sequence_player>|_sequence:=${CMAKE_CURRENT_BINARY_DIR}/no_such_folder"
            -DEXPECTED=2 -DSTDERR_LINES=1 -P ${expect})
rv_ros_test(ros_player_no_sequence_param "" ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:sequence_player>"
            -DEXPECTED=2 -DSTDERR_LINES=1 -P ${expect})
rv_ros_test(ros_player_bad_rate "" ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:sequence_player>|_sequence:=${CMAKE_CURRENT_SOURCE_DIR}|_rate:=-1"
            -DEXPECTED=2 -DSTDERR_LINES=1 -P ${expect})
# Without a master: exit 2 after roscpp's 3 s retry, not a hang (roscpp logs its retries, so no line count).
add_test(NAME ros_player_no_master COMMAND ${CMAKE_COMMAND} -E env ROS_MASTER_URI=http://127.0.0.1:9/ ROS_IP=127.0.0.1
         ROS_HOME=${CMAKE_CURRENT_BINARY_DIR}/nomaster ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:sequence_player>|_sequence:=/x"
         -DEXPECTED=2 -P ${expect})
set_tests_properties(ros_player_no_master PROPERTIES LABELS ros TIMEOUT 30)

if(TARGET omni_sim)
  # A short flight (office figure-of-eight, 2.5 s at 30 Hz, 200 Hz IMU) at a small size.
  set(seq ${CMAKE_CURRENT_BINARY_DIR}/office_short)
  add_test(NAME ros_render_sequence COMMAND omni_sim --scene office_eight --frames 75 --size 192 --supersample 1
           --out ${seq} --force)
  set_tests_properties(ros_render_sequence PROPERTIES FIXTURES_SETUP ros_sequence LABELS ros)

  add_executable(test_rv_ros_player test_player_node.cpp)
  target_link_libraries(test_rv_ros_player PRIVATE rv_ros_test_support opencv_ts)
  add_dependencies(test_rv_ros_player sequence_player)
  rv_ros_test(ros_player_topics ros_sequence $<TARGET_FILE:test_rv_ros_player>)
  set_tests_properties(ros_player_topics PROPERTIES
      ENVIRONMENT "RV_ROS_PLAYER=$<TARGET_FILE:sequence_player>;RV_ROS_SEQUENCE=${seq}")
endif()

# The launch files resolve (package found, arguments complete) and start the right binaries with the robot's
# namespace: roslaunch --args prints a node's command line without starting anything.
function(rv_ros_launch_test name launch node pattern)
  add_test(NAME ros_launch_${name} COMMAND ${CMAKE_COMMAND} -E env ROS_PACKAGE_PATH=${RV_ROS_PACKAGE_DIR}/..
           ROS_HOME=${CMAKE_CURRENT_BINARY_DIR}/launch_home roslaunch --args ${node} robovision_ros ${launch} ${ARGN})
  set_tests_properties(ros_launch_${name} PROPERTIES LABELS ros PASS_REGULAR_EXPRESSION "${pattern}")
endfunction()
rv_ros_launch_test(player sequence_player.launch /flypi/sequence_player
                   "ROS_NAMESPACE=\"/flypi\" ${RV_ROS_PACKAGE_DIR}/bin/sequence_player" sequence:=/seq)
foreach(app flypi wheelpi)
  if(TARGET ${app}_node)
    rv_ros_launch_test(${app} ${app}.launch /${app}/${app}_node
                       "ROS_NAMESPACE=\"/${app}\" ${RV_ROS_PACKAGE_DIR}/bin/${app}_node" config:=/c.yaml sequence:=/seq)
    rv_ros_launch_test(${app}_player ${app}.launch /${app}/sequence_player "bin/sequence_player"
                       config:=/c.yaml sequence:=/seq)
  endif()
endforeach()

# End to end: player + robot node on a short rendered run, odometry checked against ground truth.
#   rv_ros_e2e_test(<app> <sequence fixture> <sequence dir> <config> <max ATE m> <min odometry per frame>
#                   <max mean latency s>)
# The bounds are measured (apps/ros/README.md), not guessed.
function(rv_ros_e2e_test app seqfixture seq config maxAte minRatio maxLatency extraEnv)
  if(NOT TARGET ${app}_node)
    return()
  endif()
  if(NOT TARGET test_rv_ros_odometry)
    add_executable(test_rv_ros_odometry test_odometry_node.cpp)
    target_link_libraries(test_rv_ros_odometry PRIVATE rv_ros_test_support opencv_ts opencv_omnieval)
    add_dependencies(test_rv_ros_odometry sequence_player)
  endif()
  add_dependencies(test_rv_ros_odometry ${app}_node)
  rv_ros_test(ros_${app}_node_e2e ${seqfixture} $<TARGET_FILE:test_rv_ros_odometry>)
  set_tests_properties(ros_${app}_node_e2e PROPERTIES
      ENVIRONMENT "RV_ROS_PLAYER=$<TARGET_FILE:sequence_player>;RV_ROS_NODE=$<TARGET_FILE:${app}_node>;RV_ROS_SEQUENCE=${seq};RV_ROS_CONFIG=${config};RV_ROS_MAX_ATE_M=${maxAte};RV_ROS_MIN_OUTPUT_RATIO=${minRatio};RV_ROS_MAX_LATENCY_S=${maxLatency};${extraEnv}"
      RESOURCE_LOCK ros_cpu)  # timing-sensitive: not next to another node test
endfunction()

if(TARGET omni_sim)
  # FlyPi: 5 s of the office figure-of-eight (150 frames at 30 Hz, 200 Hz IMU), 320 px.
  set(flight ${CMAKE_CURRENT_BINARY_DIR}/office_flight)
  add_test(NAME ros_render_flight COMMAND omni_sim --scene office_eight --frames 150 --size 320 --supersample 1
           --out ${flight} --force)
  set_tests_properties(ros_render_flight PROPERTIES FIXTURES_SETUP ros_flight LABELS ros)
  # Measured (shared machine, 12 runs): ATE 0.068 m, first pose at frame 2, then a pose for every frame, 8-11 ms
  # mean latency; the latency bound is one frame period (the node keeps up with 30 Hz).
  rv_ros_e2e_test(flypi ros_flight ${flight} ${PROJECT_SOURCE_DIR}/data/apps/flypi/flypi.yaml 0.10 0.95 0.033 "")
  if(TARGET wheelpi_node)
    # WheelPi: the indoor ground circle with wheels0/data.csv (15 Hz camera as the wheelpi tests use), 320 px.
    set(drive ${CMAKE_CURRENT_BINARY_DIR}/indoor_drive)
    add_test(NAME ros_render_drive COMMAND omni_sim --scene indoor --vehicle ground --frames 90 --size 320
             --supersample 1 --camera-rate 15 --out ${drive} --force)
    set_tests_properties(ros_render_drive PROPERTIES FIXTURES_SETUP ros_drive LABELS ros)
    # Measured (3 runs, shared machine, wheelpi at 2de5eb6): ATE 0.0027 m over 2.74 m (wheelpi --sequence on the
    # same folder: camera ATE 0.0024 m, the node 0.0026 m), first pose at frame 14 (0.9 s static IMU start), then a pose for every frame,
    # 17-18 ms mean latency; latency bound = one frame period (15 Hz).
    rv_ros_e2e_test(wheelpi ros_drive ${drive} ${PROJECT_SOURCE_DIR}/data/apps/wheelpi/wheelpi.yaml 0.005 0.95 0.066
                    "RV_ROS_USE_IMU_YAML=1")
  endif()
endif()

# The arm (apps/arm): the arm part of the bridge, the nodes' bad input, the launch file, and end to end:
# arm_sim_node + arm_node perform scenario 2 through topics; a sensor disconnected after step 1 stops the node; a
# fault of a fault file fires in the simulator and the node replans to the goal; a robot that does not answer
# stops the node after the execution timeout.
if(TARGET rv_ros_arm_bridge)
  add_executable(test_rv_ros_arm_bridge test_main.cpp test_arm_bridge.cpp)
  target_link_libraries(test_rv_ros_arm_bridge PRIVATE rv_ros_arm_bridge opencv_ts robovision_common)
  # one entry for the 11 cases (0.01 s of work): per-case entries cost a process start each, about 1.2 s at load 10
  add_test(NAME ros_arm_bridge_unit COMMAND test_rv_ros_arm_bridge)
  set_tests_properties(ros_arm_bridge_unit PROPERTIES LABELS "ros;accuracy")

  rv_ros_test(ros_arm_node_no_world "" ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:arm_node>" -DEXPECTED=2 -DSTDERR_LINES=1 -P ${expect})
  rv_ros_test(ros_arm_node_bad_input "" ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:arm_node>|_scenario:=2|_input:=laser"
              -DEXPECTED=2 -DSTDERR_LINES=1 -P ${expect})
  rv_ros_test(ros_arm_sim_node_bad_view "" ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:arm_sim_node>|_scenario:=2|_view:=12"
              -DEXPECTED=2 -DSTDERR_LINES=1 -P ${expect})
  rv_ros_test(ros_arm_sim_node_bad_scene "" ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:arm_sim_node>|_scene:=${CMAKE_CURRENT_BINARY_DIR}/none.yml"
              -DEXPECTED=2 -DSTDERR_LINES=1 -P ${expect})
  rv_ros_test(ros_arm_node_bad_execution_timeout "" ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:arm_node>|_scenario:=2|_execution_timeout:=0"
              -DEXPECTED=2 -DSTDERR_LINES=1 -P ${expect})
  rv_ros_test(ros_arm_sim_node_bad_faults "" ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:arm_sim_node>|_scenario:=2|_faults:=${PROJECT_SOURCE_DIR}/data/apps/arm/scenario2.yml"
              -DEXPECTED=2 -DSTDERR_LINES=1 -P ${expect})
  rv_ros_launch_test(arm arm.launch /arm/arm_node "ROS_NAMESPACE=\"/arm\" ${RV_ROS_PACKAGE_DIR}/bin/arm_node" scenario:=2)

  add_executable(test_rv_ros_arm test_arm_node.cpp)
  target_link_libraries(test_rv_ros_arm PRIVATE rv_ros_test_support rv_ros_arm_bridge opencv_ts)
  add_dependencies(test_rv_ros_arm arm_node arm_sim_node)
  rv_ros_test(ros_arm_node_e2e "" $<TARGET_FILE:test_rv_ros_arm>)
  set_tests_properties(ros_arm_node_e2e PROPERTIES
      ENVIRONMENT "RV_ROS_ARM_NODE=$<TARGET_FILE:arm_node>;RV_ROS_ARM_SIM_NODE=$<TARGET_FILE:arm_sim_node>;RV_SEC_DATA=${PROJECT_SOURCE_DIR}/data/sec;RV_ARM_DATA=${PROJECT_SOURCE_DIR}/data/apps/arm"
      RESOURCE_LOCK ros_cpu)
endif()

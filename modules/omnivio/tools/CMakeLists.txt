# Command-line tools of cv::omnivo (standalone build only).
foreach(tool omni_sim traj_eval omnivo_run)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}.cpp)
    add_executable(${tool} ${tool}.cpp tool_common.hpp)
    target_link_libraries(${tool} PRIVATE opencv_omnivo)
    install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

# Tool tests: exit codes on bad input (one stderr line) and a small end-to-end run.
if(BUILD_TESTS AND TARGET omni_sim AND TARGET traj_eval)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/tooltest)
  set(data ${RV_TEST_DATA_DIR}/omnivo)
  function(omnivo_tool_test name expected)
    string(REPLACE ";" "|" cmd "${ARGN}")
    add_test(NAME omnivo_tool_${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECTED=${expected} -DSTDERR_LINES=${RV_LINES}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
    set_tests_properties(omnivo_tool_${name} PROPERTIES LABELS "accuracy;omnivo")
  endfunction()
  set(RV_LINES 1)
  omnivo_tool_test(sim_no_scene 2 $<TARGET_FILE:omni_sim> --out ${out}/x)
  omnivo_tool_test(sim_bad_scene 2 $<TARGET_FILE:omni_sim> --scene mars --out ${out}/x)
  omnivo_tool_test(sim_bad_frames 2 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/x --frames 0)
  omnivo_tool_test(sim_bad_calibration 2 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/x --calibration magic)
  omnivo_tool_test(sim_too_many_frames 2 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/x --frames 100000)
  omnivo_tool_test(sim_non_empty_out 2 $<TARGET_FILE:omni_sim> --scene indoor --out ${CMAKE_CURRENT_SOURCE_DIR} --trajectory-only)
  omnivo_tool_test(eval_missing_gt 2 $<TARGET_FILE:traj_eval> --gt ${out}/none.txt --est ${out}/none.txt)
  omnivo_tool_test(eval_bad_columns 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_bad_columns.txt --est ${data}/traj_gt_office.txt)
  omnivo_tool_test(eval_unsorted 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_unsorted.txt)
  omnivo_tool_test(eval_bad_align 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_gt_office.txt --align sim4)
  omnivo_tool_test(eval_no_overlap 1 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_late.txt)
  unset(RV_LINES)
  omnivo_tool_test(eval_ok 0 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_est_office.txt
                   --align se3 --json)
  omnivo_tool_test(sim_trajectory_only 0 $<TARGET_FILE:omni_sim> --scene office_eight --out ${out}/office --trajectory-only --force)
  set(RV_LINES 1)
  omnivo_tool_test(run_no_sequence 2 $<TARGET_FILE:omnivo_run> --out ${out}/vo)
  omnivo_tool_test(run_missing_sequence 2 $<TARGET_FILE:omnivo_run> --sequence ${out}/does_not_exist --out ${out}/vo)
  omnivo_tool_test(run_bad_method 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --method sideways --out ${out}/vo)
  omnivo_tool_test(run_bad_window 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --window 1 --out ${out}/vo)
  omnivo_tool_test(run_bad_align 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --align sim4 --out ${out}/vo)
  omnivo_tool_test(run_no_calibration 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/vo_no_calibration --out ${out}/vo)
  omnivo_tool_test(run_non_empty_out 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --out ${CMAKE_CURRENT_SOURCE_DIR})
  unset(RV_LINES)
  # 12 frames are too few to initialise: exit 1 (ran, no estimate).
  omnivo_tool_test(run_too_short 1 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --out ${out}/vo_tiny --force --quiet)
  # A 3 s indoor flight rendered by omni_sim, then the VO with evaluation, vision only and with the IMU.
  omnivo_tool_test(sim_render_vo 0 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/vo_indoor --frames 90 --size 480
                   --supersample 1 --force)
  set_tests_properties(omnivo_tool_sim_render_vo PROPERTIES FIXTURES_SETUP vo_sequence)
  omnivo_tool_test(run_eval 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor --out ${out}/vo_run --eval --force --quiet)
  omnivo_tool_test(run_eval_imu 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor --out ${out}/vo_run_imu --imu --eval --force --quiet)
  omnivo_tool_test(run_eval_hand_on 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor --out ${out}/vo_run_hand_on
                   --hand-on-anchors --eval --force --quiet)
  omnivo_tool_test(run_eval_imu_time_offset 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor
                   --out ${out}/vo_run_imu_offset --imu --imu-time-offset auto --eval --force --quiet)
  omnivo_tool_test(run_eval_n6 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor --out ${out}/vo_run_n6
                   --refine-keyframes 0 --anchor-ray exact --eval --force --quiet)
  omnivo_tool_test(run_eval_imu_absolute 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor
                   --out ${out}/vo_run_imu_absolute --imu --absolute-vision-updates --eval --force --quiet)
  set_tests_properties(omnivo_tool_run_eval omnivo_tool_run_eval_imu omnivo_tool_run_eval_hand_on
                       omnivo_tool_run_eval_imu_absolute omnivo_tool_run_eval_imu_time_offset omnivo_tool_run_eval_n6
                       PROPERTIES FIXTURES_REQUIRED vo_sequence)
  set(RV_LINES 1)
  omnivo_tool_test(run_imu_missing 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/vo_no_imu --imu --out ${out}/vo)
  omnivo_tool_test(run_bad_imu_noise 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-noise ${data}/no_such_sensor.yaml --out ${out}/vo)
  omnivo_tool_test(run_imu_noise_not_imu 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-noise ${data}/cam0_sensor.yaml --out ${out}/vo)
  omnivo_tool_test(run_bad_camera_imu 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --camera-imu ${data}/sensor_bad_rotation.yaml --out ${out}/vo)
  omnivo_tool_test(run_bad_refine_keyframes 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny
                   --refine-keyframes -2 --out ${out}/vo)
  omnivo_tool_test(run_bad_anchor_ray 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny
                   --anchor-ray fixed --out ${out}/vo)
  omnivo_tool_test(run_time_offset_without_imu 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny
                   --imu-time-offset 0.01 --out ${out}/vo)
  omnivo_tool_test(run_bad_time_offset 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-time-offset 3 --out ${out}/vo)
  omnivo_tool_test(run_bad_time_offset_text 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-time-offset 0.01s --out ${out}/vo)
  # 12 frames: too few vision-only poses to estimate the offset from.
  omnivo_tool_test(run_time_offset_unobservable 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-time-offset auto --out ${out}/vo)
  unset(RV_LINES)
  omnivo_tool_test(sim_render_tiny 0 $<TARGET_FILE:omni_sim> --scene urban_canyon --out ${out}/urban --frames 3 --size 96
                   --supersample 1 --drop-rate 0.3 --time-offset 0.01 --force)
endif()

# omnivo_run, the command-line visual odometry of cv::omnivio (standalone build only). It links omnisim for
# one default: without cam0/sensor.yaml the rig falls back to omni_sim's (Flight::cameraToBody).
include(${PROJECT_SOURCE_DIR}/modules/omnieval/tools/omni_tool_test.cmake)
if(NOT TARGET opencv_omnisim)
  message(STATUS "omnivo_run: skipped (needs BUILD_OMNISIM)")
  return()
endif()
omni_add_tool(omnivo_run opencv_omnivio opencv_omnisim opencv_imgcodecs)

# Tool tests: exit codes on bad input (one stderr line) and end-to-end runs on a sequence omni_sim renders.
if(BUILD_TESTS AND TARGET omni_sim)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/tooltest)
  set(data ${RV_TEST_DATA_DIR}/omnivo)
  set(RV_LINES 1)
  omni_tool_test(omnivio run_no_sequence 2 $<TARGET_FILE:omnivo_run> --out ${out}/vo)
  omni_tool_test(omnivio run_missing_sequence 2 $<TARGET_FILE:omnivo_run> --sequence ${out}/does_not_exist --out ${out}/vo)
  omni_tool_test(omnivio run_bad_method 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --method sideways --out ${out}/vo)
  omni_tool_test(omnivio run_bad_window 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --window 1 --out ${out}/vo)
  omni_tool_test(omnivio run_bad_align 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --align sim4 --out ${out}/vo)
  omni_tool_test(omnivio run_no_calibration 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/vo_no_calibration --out ${out}/vo)
  omni_tool_test(omnivio run_non_empty_out 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --out ${CMAKE_CURRENT_SOURCE_DIR})
  unset(RV_LINES)
  # 12 frames are too few to initialise: exit 1 (ran, no estimate).
  omni_tool_test(omnivio run_too_short 1 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --out ${out}/vo_tiny --force --quiet)
  # A 3 s indoor flight rendered by omni_sim, then the VO with evaluation, vision only and with the IMU.
  omni_tool_test(omnivio sim_render_vo 0 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/vo_indoor --frames 90 --size 480
                   --supersample 1 --force)
  set_tests_properties(omnivio_tool_sim_render_vo PROPERTIES FIXTURES_SETUP vo_sequence)
  omni_tool_test(omnivio run_eval 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor --out ${out}/vo_run --eval --force --quiet)
  omni_tool_test(omnivio run_eval_imu 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor --out ${out}/vo_run_imu --imu --eval --force --quiet)
  omni_tool_test(omnivio run_eval_hand_on 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor --out ${out}/vo_run_hand_on
                   --hand-on-anchors --eval --force --quiet)
  omni_tool_test(omnivio run_eval_imu_time_offset 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor
                   --out ${out}/vo_run_imu_offset --imu --imu-time-offset auto --eval --force --quiet)
  omni_tool_test(omnivio run_eval_imu_online_time_offset 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor
                   --out ${out}/vo_run_imu_online_offset --imu --online-time-offset --eval --force --quiet)
  omni_tool_test(omnivio run_eval_n6 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor --out ${out}/vo_run_n6
                   --refine-keyframes 0 --anchor-ray exact --eval --force --quiet)
  omni_tool_test(omnivio run_eval_imu_absolute 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor
                   --out ${out}/vo_run_imu_absolute --imu --absolute-vision-updates --eval --force --quiet)
  # Degraded data (issue #17): a 0.7 s blackout without the IMU (a new segment, segments.json), repeated stamps with it.
  omni_tool_test(omnivio run_degrade_lens_covered 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor
                   --out ${out}/vo_run_covered --degrade lens-covered --degrade-start 1.2 --degrade-duration 0.7 --eval
                   --force --quiet)
  omni_tool_test(omnivio run_degrade_duplicates_imu 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor
                   --out ${out}/vo_run_duplicates --imu --degrade duplicate-timestamps --degrade-start 1 --eval --force
                   --quiet)
  # The timestamps going back (omni_degrade cannot store them: the Multi-FoV reader rejects them) while running.
  omni_tool_test(omnivio run_degrade_backward_timestamps 0 $<TARGET_FILE:omnivo_run> --sequence ${out}/vo_indoor
                   --out ${out}/vo_run_backward --degrade nonmonotonic-timestamps --degrade-start 1 --eval --force
                   --quiet)
  set_tests_properties(omnivio_tool_run_degrade_lens_covered omnivio_tool_run_degrade_duplicates_imu
                       omnivio_tool_run_degrade_backward_timestamps PROPERTIES FIXTURES_REQUIRED vo_sequence)
  set_tests_properties(omnivio_tool_run_eval omnivio_tool_run_eval_imu omnivio_tool_run_eval_hand_on
                       omnivio_tool_run_eval_imu_absolute omnivio_tool_run_eval_imu_time_offset omnivio_tool_run_eval_n6
                       omnivio_tool_run_eval_imu_online_time_offset PROPERTIES FIXTURES_REQUIRED vo_sequence)
  set(RV_LINES 1)
  omni_tool_test(omnivio run_imu_missing 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/vo_no_imu --imu --out ${out}/vo)
  omni_tool_test(omnivio run_bad_imu_noise 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-noise ${data}/no_such_sensor.yaml --out ${out}/vo)
  omni_tool_test(omnivio run_imu_noise_not_imu 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-noise ${data}/cam0_sensor.yaml --out ${out}/vo)
  omni_tool_test(omnivio run_bad_camera_imu 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --camera-imu ${data}/sensor_bad_rotation.yaml --out ${out}/vo)
  omni_tool_test(omnivio run_bad_refine_keyframes 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny
                   --refine-keyframes -2 --out ${out}/vo)
  omni_tool_test(omnivio run_bad_degrade 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny
                   --degrade fog --out ${out}/vo)
  omni_tool_test(omnivio run_bad_anchor_ray 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny
                   --anchor-ray fixed --out ${out}/vo)
  omni_tool_test(omnivio run_time_offset_without_imu 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny
                   --imu-time-offset 0.01 --out ${out}/vo)
  omni_tool_test(omnivio run_bad_time_offset 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-time-offset 3 --out ${out}/vo)
  omni_tool_test(omnivio run_online_time_offset_without_imu 2 $<TARGET_FILE:omnivo_run>
                   --sequence ${data}/office_eight_tiny --online-time-offset --out ${out}/vo)
  omni_tool_test(omnivio run_bad_time_offset_text 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-time-offset 0.01s --out ${out}/vo)
  # 12 frames: too few vision-only poses to estimate the offset from.
  omni_tool_test(omnivio run_time_offset_unobservable 2 $<TARGET_FILE:omnivo_run> --sequence ${data}/office_eight_tiny --imu
                   --imu-time-offset auto --out ${out}/vo)
  unset(RV_LINES)
endif()

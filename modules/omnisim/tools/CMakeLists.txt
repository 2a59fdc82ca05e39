# omni_sim, the command-line simulator of cv::omnisim (standalone build only).
include(${PROJECT_SOURCE_DIR}/modules/omnieval/tools/omni_tool_test.cmake)
omni_add_tool(omni_sim opencv_omnisim opencv_imgcodecs)

# Tool tests: exit codes on bad input (one stderr line) and small end-to-end renderings.
if(BUILD_TESTS)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/tooltest)
  set(RV_LINES 1)
  omni_tool_test(omnisim no_scene 2 $<TARGET_FILE:omni_sim> --out ${out}/x)
  omni_tool_test(omnisim bad_scene 2 $<TARGET_FILE:omni_sim> --scene mars --out ${out}/x)
  omni_tool_test(omnisim bad_frames 2 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/x --frames 0)
  omni_tool_test(omnisim bad_calibration 2 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/x --calibration magic)
  omni_tool_test(omnisim too_many_frames 2 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/x --frames 100000)
  omni_tool_test(omnisim non_empty_out 2 $<TARGET_FILE:omni_sim> --scene indoor --out ${CMAKE_CURRENT_SOURCE_DIR} --trajectory-only)
  # issue #19: the exposure time needs the sensor model (urban_loop, fast_yaw without --ideal), in [0, 0.1] s
  omni_tool_test(omnisim exposure_time_legacy_scene 2 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/x
                 --exposure-time 0.01)
  omni_tool_test(omnisim exposure_time_ideal 2 $<TARGET_FILE:omni_sim> --scene fast_yaw --out ${out}/x --ideal
                 --exposure-time 0.01)
  omni_tool_test(omnisim exposure_time_range 2 $<TARGET_FILE:omni_sim> --scene urban_loop --out ${out}/x
                 --exposure-time 0.5)
  unset(RV_LINES)
  omni_tool_test(omnisim render_urban_loop 0 $<TARGET_FILE:omni_sim> --scene urban_loop --out ${out}/loop --frames 3
                 --size 96 --supersample 1 --exposure-time 0.02 --force)
  omni_tool_test(omnisim render_fast_yaw_ideal 0 $<TARGET_FILE:omni_sim> --scene fast_yaw --out ${out}/fast_yaw
                 --frames 3 --size 96 --supersample 1 --ideal --force)
  omni_tool_test(omnisim trajectory_only 0 $<TARGET_FILE:omni_sim> --scene office_eight --out ${out}/office --trajectory-only --force)
  omni_tool_test(omnisim render_tiny 0 $<TARGET_FILE:omni_sim> --scene urban_canyon --out ${out}/urban --frames 3 --size 96
                 --supersample 1 --drop-rate 0.3 --time-offset 0.01 --force)
  # Ctrl-C during a 400-frame rendering: exit 130 and a complete shorter sequence (index, summary, whole PNGs).
  add_test(NAME omnisim_tool_interrupt
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test_stop_signal.sh --watch ${out}/stopped
                   --expect ${out}/stopped/info/images.txt --expect ${out}/stopped/summary.json --
                   $<TARGET_FILE:omni_sim> --scene office_eight --out ${out}/stopped --frames 400 --size 192
                   --supersample 1)
  set_tests_properties(omnisim_tool_interrupt PROPERTIES LABELS "tools;omnisim;omni" TIMEOUT 120)
endif()

# omni_degrade: degraded copies of a sequence (issue #17); bad input exits 2 with one line, a run on a tiny render.
omni_add_tool(omni_degrade opencv_omnisim opencv_imgcodecs)
if(BUILD_TESTS)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/tooltest)
  set(RV_LINES 1)
  omni_tool_test(omnisim degrade_no_case 2 $<TARGET_FILE:omni_degrade> --in ${out}/degrade_in --out ${out}/d)
  omni_tool_test(omnisim degrade_bad_case 2 $<TARGET_FILE:omni_degrade> --in ${out}/degrade_in --out ${out}/d --case fog)
  omni_tool_test(omnisim degrade_timestamps_refused 2 $<TARGET_FILE:omni_degrade> --in ${out}/degrade_in --out ${out}/d
                 --case duplicate-timestamps)
  omni_tool_test(omnisim degrade_backward_timestamps_refused 2 $<TARGET_FILE:omni_degrade> --in ${out}/degrade_in
                 --out ${out}/d --case nonmonotonic-timestamps)
  omni_tool_test(omnisim degrade_bad_rate 2 $<TARGET_FILE:omni_degrade> --in ${out}/degrade_in --out ${out}/d
                 --case black --rate 2)
  omni_tool_test(omnisim degrade_missing_input 2 $<TARGET_FILE:omni_degrade> --in ${out}/does_not_exist --out ${out}/d
                 --case black)
  unset(RV_LINES)
  omni_tool_test(omnisim degrade_render 0 $<TARGET_FILE:omni_sim> --scene indoor --out ${out}/degrade_in --frames 12
                 --size 96 --supersample 1 --force)
  set_tests_properties(omnisim_tool_degrade_render PROPERTIES FIXTURES_SETUP degrade_sequence)
  omni_tool_test(omnisim degrade_dropped 0 $<TARGET_FILE:omni_degrade> --in ${out}/degrade_in --out ${out}/degrade_out
                 --case dropped --start 0.05 --rate 0.5 --force)
  omni_tool_test(omnisim degrade_imu_gap 0 $<TARGET_FILE:omni_degrade> --in ${out}/degrade_in --out ${out}/degrade_gap
                 --case imu-gap --start 0.1 --duration 0.1 --force)
  set_tests_properties(omnisim_tool_degrade_no_case omnisim_tool_degrade_bad_case omnisim_tool_degrade_timestamps_refused
                       omnisim_tool_degrade_backward_timestamps_refused
                       omnisim_tool_degrade_bad_rate omnisim_tool_degrade_dropped omnisim_tool_degrade_imu_gap
                       PROPERTIES FIXTURES_REQUIRED degrade_sequence)
endif()

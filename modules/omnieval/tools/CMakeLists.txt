# traj_eval, the command-line trajectory evaluation of cv::omnieval (standalone build only).
include(omni_tool_test.cmake)
omni_add_tool(traj_eval opencv_omnieval opencv_imgcodecs)

# Tool tests: exit codes on bad input (one stderr line) and a small run on bundled files.
if(BUILD_TESTS)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/tooltest)
  set(data ${RV_TEST_DATA_DIR}/omnivo)
  set(RV_LINES 1)
  omni_tool_test(omnieval missing_gt 2 $<TARGET_FILE:traj_eval> --gt ${out}/none.txt --est ${out}/none.txt)
  omni_tool_test(omnieval bad_columns 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_bad_columns.txt --est ${data}/traj_gt_office.txt)
  omni_tool_test(omnieval unsorted 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_unsorted.txt)
  omni_tool_test(omnieval bad_align 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_gt_office.txt --align sim4)
  omni_tool_test(omnieval no_overlap 1 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_late.txt)
  # --segments (issue #17): a missing or malformed labels file, one that does not fit the estimate, two --est
  omni_tool_test(omnieval segments_missing 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt
                 --est ${data}/traj_est_office.txt --segments ${out}/none.txt)
  omni_tool_test(omnieval segments_malformed 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt
                 --est ${data}/traj_est_office.txt --segments ${data}/traj_est_office.txt)
  omni_tool_test(omnieval segments_not_fitting 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt
                 --est ${data}/traj_est_office.txt --segments ${data}/segments_too_few.txt)
  omni_tool_test(omnieval segments_two_estimates 2 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt
                 --est ${data}/traj_est_office.txt --est ${data}/traj_est_office.txt
                 --segments ${data}/segments_est_office.txt)
  unset(RV_LINES)
  omni_tool_test(omnieval ok 0 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_est_office.txt
                 --align se3 --json)
  # the two segments of the labels file (200 poses before 20 s, 185 from 20 s), each aligned on its own
  set(RV_STDOUT "segment 0 \\(0.00-19.90 s, 200 poses\\): ATE 0\\.0[0-9]+ m.*segment 1 \\(20.00-38.40 s, 185 poses\\): ATE 0\\.0")
  omni_tool_test(omnieval segments 0 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_est_office.txt
                 --segments ${data}/segments_est_office.txt)
  set(RV_STDOUT "\"segment\": 1, \"start_s\": 20.000000, \"end_s\": 38.400000, \"poses\": 185, \"evaluated\": true")
  omni_tool_test(omnieval segments_json 0 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt
                 --est ${data}/traj_est_office.txt --segments ${data}/segments_est_office.txt --json)
  unset(RV_STDOUT)
endif()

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
  unset(RV_LINES)
  omni_tool_test(omnieval ok 0 $<TARGET_FILE:traj_eval> --gt ${data}/traj_gt_office.txt --est ${data}/traj_est_office.txt
                 --align se3 --json)
endif()

# Top-level samples (issue #13): one short program per module family, showing a user how to call it, in the
# style of OpenCV's samples (cv::CommandLineParser, <= 100 lines). The module folders hold the full command-line
# tools (modules/<m>/tools: every option, path safety, JSON). Built and smoke-run by CTest (label samples).
function(rv_sample name)
  set(libs ${ARGN})
  foreach(lib ${libs})
    if(NOT TARGET ${lib})
      message(STATUS "sample ${name}: skipped (needs ${lib})")
      return()
    endif()
  endforeach()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${libs} opencv_core opencv_imgcodecs)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endfunction()

rv_sample(epf_denoise_images opencv_epf)
rv_sample(omni_vo_folder opencv_omnivio opencv_omnicam opencv_omnieval opencv_imgproc)
rv_sample(sec_plan_scene opencv_sec)

if(NOT BUILD_TESTS)
  return()
endif()
set(work ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set(expect ${PROJECT_SOURCE_DIR}/modules/omnieval/tools/expect_exit.cmake)
# sample_test(<name> <exit code> <command...>): the command's exit code must be the given one.
function(sample_test name code)
  string(REPLACE ";" "|" cmd "${ARGN}")
  add_test(NAME sample_${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECTED=${code} -P ${expect})
  set_tests_properties(sample_${name} PROPERTIES LABELS samples TIMEOUT 120)
endfunction()
add_test(NAME sample_clean COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}'")
set_tests_properties(sample_clean PROPERTIES FIXTURES_SETUP sample_work LABELS samples)

if(TARGET epf_denoise_images)
  sample_test(epf_denoise_images 0 $<TARGET_FILE:epf_denoise_images> --input=${RV_TEST_DATA_DIR}/epf/images
              --output=${work}/epf --threshold=-1)
  sample_test(epf_denoise_images_same_folder 2 $<TARGET_FILE:epf_denoise_images> --input=${RV_TEST_DATA_DIR}/epf/images
              --output=${RV_TEST_DATA_DIR}/epf/images)
  sample_test(epf_denoise_images_even_window 2 $<TARGET_FILE:epf_denoise_images> --input=${RV_TEST_DATA_DIR}/epf/images
              --output=${work}/epf_even --d=4)
endif()
if(TARGET sec_plan_scene)
  sample_test(sec_plan_scene 0 $<TARGET_FILE:sec_plan_scene> --scene=${RV_TEST_DATA_DIR}/sec/scenario2_pick_and_place.yml
              "--goal=pick_and_place red_apple plate" --ontology=${RV_TEST_DATA_DIR}/sec/ontology.yml)
  sample_test(sec_plan_scene_unknown_object 2 $<TARGET_FILE:sec_plan_scene>
              --scene=${RV_TEST_DATA_DIR}/sec/scenario2_pick_and_place.yml "--goal=pick_and_place banana plate"
              --ontology=${RV_TEST_DATA_DIR}/sec/ontology.yml)
endif()
if(TARGET omni_vo_folder AND TARGET omni_sim)
  # the indoor flight the omnivio tool tests render (fixture vo_sequence), read as a plain folder of images
  set(seq ${PROJECT_BINARY_DIR}/modules/omnivio/tools/tooltest/vo_indoor)
  sample_test(omni_vo_folder 0 $<TARGET_FILE:omni_vo_folder> --images=${seq}/data/img --calibration=${seq}/calib_results.txt
              --out=${work}/vo_traj.txt --tracks=${work}/vo_tracks.png --tracks-frame=40)
  sample_test(omni_vo_folder_no_images 2 $<TARGET_FILE:omni_vo_folder> --images=${work}/none
              --calibration=${seq}/calib_results.txt --out=${work}/vo_none.txt)
  set_tests_properties(sample_omni_vo_folder sample_omni_vo_folder_no_images PROPERTIES FIXTURES_REQUIRED "vo_sequence;sample_work")
endif()
foreach(t epf_denoise_images epf_denoise_images_even_window)
  if(TEST sample_${t})
    set_tests_properties(sample_${t} PROPERTIES FIXTURES_REQUIRED sample_work)
  endif()
endforeach()

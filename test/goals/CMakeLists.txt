# The README's headline odometry goals, guarded in CI (ctest -L goals): full-resolution flights rendered by
# omni_sim (seed 0, the seed of the README's tables), the default omnivo_run, limits = the issue goals quoted
# in modules/omnivo/README.md. Each flight is rendered once (a CTest fixture) and reused by its checks.
if(NOT (TARGET omni_sim AND TARGET omnivo_run))
  return()
endif()
set(goal_script ${CMAKE_CURRENT_SOURCE_DIR}/vo_goal.sh)
set(goal_work ${CMAKE_CURRENT_BINARY_DIR})

# vo_goal_flight(<name> <omni_sim args...>): renders flight <name> as the fixture goal_flight_<name>
function(vo_goal_flight name)
  add_test(NAME goals_render_${name}
           COMMAND bash ${goal_script} render --sim $<TARGET_FILE:omni_sim> --out ${goal_work}/${name} ${ARGN})
  set_tests_properties(goals_render_${name} PROPERTIES LABELS goals FIXTURES_SETUP goal_flight_${name} TIMEOUT 900)
endfunction()

# vo_goal(<test> <flight> <vo_goal.sh check args...>)
function(vo_goal test flight)
  add_test(NAME goals_${test}
           COMMAND bash ${goal_script} check --run $<TARGET_FILE:omnivo_run> --sequence ${goal_work}/${flight}
                   --out ${goal_work}/out_${test} ${ARGN})
  set_tests_properties(goals_${test} PROPERTIES LABELS goals FIXTURES_REQUIRED goal_flight_${flight} TIMEOUT 600)
endfunction()

# Seed 0 at full resolution (480 x 480, 2 x 2 supersampling), the flights of the README's tables.
vo_goal_flight(office_eight --scene office_eight --seed 0)
vo_goal_flight(indoor --scene indoor --seed 0)
vo_goal_flight(urban_canyon --scene urban_canyon --seed 0)

# Office figure-of-eight with the IMU (se3, metric): final displacement <= 0.05 m, |scale error| <= 1 %.
# Measured 16 Dec 2026: inverse 0.0259 m / +0.27 %, forward 0.0308 m / -0.16 %.
vo_goal(office_imu_inverse office_eight --imu --max final_displacement_m=0.05 --max-abs scale_error=0.01)
vo_goal(office_imu_forward office_eight --imu --method forward
        --max final_displacement_m=0.05 --max-abs scale_error=0.01)

# Indoor circle, vision only (sim3): final displacement <= 0.25 % of the path.
# Measured 16 Dec 2026: inverse 0.055 %, forward 0.106 %.
vo_goal(indoor_inverse indoor --max final_displacement_pct=0.25)
vo_goal(indoor_forward indoor --method forward --max final_displacement_pct=0.25)

# Urban canyon, vision only (sim3), the whole 400 m street: final displacement <= 1 % and ATE <= 0.5 % of
# the path. Measured 16 Dec 2026: inverse 0.798 % / 0.268 %, forward 0.936 % / 0.108 %.
vo_goal(urban_inverse urban_canyon --max final_displacement_pct=1.0 --max ate_pct=0.5)
vo_goal(urban_forward urban_canyon --method forward --max final_displacement_pct=1.0 --max ate_pct=0.5)

# The checker itself: a limit below the measured figure must fail the check with exit 1 (2 = it broke).
add_test(NAME goals_checker_detects_a_miss
         COMMAND bash -c "bash '${goal_script}' check --run '$<TARGET_FILE:omnivo_run>' --sequence '${goal_work}/indoor' --out '${goal_work}/out_checker' --max final_displacement_pct=0.01; test $? -eq 1")
set_tests_properties(goals_checker_detects_a_miss PROPERTIES LABELS goals FIXTURES_REQUIRED goal_flight_indoor TIMEOUT 600)

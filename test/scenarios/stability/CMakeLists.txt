# The closed loop's snapshots and its linearization (scenarios/stability.cmake).
if(TARGET aerobull_stability)
  aerobull_add_test(NAME stability_test SOURCES closed_loop_test.cpp linearize_test.cpp
    LIBS aerobull::stability LABELS fast)
  target_compile_definitions(stability_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# the command line: a stable push (exit 0, JSON with modes), an unknown phase (exit 2)
if(TARGET aerobull)
  add_test(NAME aerobull_stability_cli COMMAND bash -c
    "set -e; out=$($<TARGET_FILE:aerobull> stability ${PROJECT_SOURCE_DIR}/test/scenarios/data/short_push.yaml --phase push --json --modes 3); echo \"$out\" | grep -q '\"damping_ratio\"'; rc=0; $<TARGET_FILE:aerobull> stability ${PROJECT_SOURCE_DIR}/test/scenarios/data/short_push.yaml --phase nope || rc=$?; test $rc -eq 2")
  set_tests_properties(aerobull_stability_cli PROPERTIES LABELS fast TIMEOUT 60)
endif()

# SITL: the vehicle's loop (hw/) against the MuJoCo plant with the servo emulators, in
# wall-clock time. Each case's runtime is its wall-clock flight plus set-up.
if(TARGET aerobull_sitl)
  # hover 5 s with the plate moving, servo faults: a few seconds each
  aerobull_add_test(NAME sitl_test SOURCES sitl_hover_test.cpp sitl_fault_test.cpp
                    wall_contact_detector_test.cpp
                    LIBS aerobull::sitl LABELS fast TIMEOUT 120)
  target_compile_definitions(sitl_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Case 1 up to its first contact phase through the loop: 22 s of wall-clock flight
  aerobull_add_test(NAME sitl_push_test SOURCES sitl_push_test.cpp
                    LIBS aerobull::sitl LABELS fast TIMEOUT 120)
  target_compile_definitions(sitl_push_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # the simulator's servo models and hw/'s servo data state the same speeds
  aerobull_add_test(NAME sitl_servo_speed_agreement_test SOURCES servo_speed_agreement_test.cpp
                    LIBS aerobull::sitl LABELS fast)
  # the plate to 0.1 m at the lead screw's ~1 mm/s: about 100 s of flight
  aerobull_add_test(NAME sitl_plate_travel_test SOURCES sitl_plate_travel_test.cpp
                    LIBS aerobull::sitl LABELS slow TIMEOUT 400)
  target_compile_definitions(sitl_plate_travel_test PRIVATE
                             AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# the two-process SITL over the DDS link: the PX4 stand-in in the test, `aerobull companion
# --dds` as a child process; about 10 s of wall-clock flight per case
if(TARGET aerobull_sitl_dds)
  aerobull_add_test(NAME sitl_dds_test SOURCES sitl_dds_test.cpp
                    LIBS aerobull::sitl_dds aerobull::process LABELS fast TIMEOUT 120
                    ENVIRONMENT ${AEROBULL_FASTDDS_TEST_ENVIRONMENT})
  add_dependencies(sitl_dds_test aerobull)
  target_compile_definitions(sitl_dds_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             AEROBULL_BINARY="$<TARGET_FILE:aerobull>")
  # Case 1 up to its first contact phase over DDS: 22 s of wall-clock flight plus the
  # in-process run of the same phases, 23 s in all. Labelled slow although it takes less than
  # 30 s: a flight this long over two processes is what host stalls disarm (see the README,
  # "DDS link"): at load average 4.7 all three attempts were disarmed once, which the fast
  # stage (under ASan, tests in parallel) would make the rule
  aerobull_add_test(NAME sitl_dds_push_test SOURCES sitl_dds_push_test.cpp
                    LIBS aerobull::sitl_dds aerobull::process LABELS slow TIMEOUT 240
                    ENVIRONMENT ${AEROBULL_FASTDDS_TEST_ENVIRONMENT})
  add_dependencies(sitl_dds_push_test aerobull)
  target_compile_definitions(sitl_dds_push_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             AEROBULL_BINARY="$<TARGET_FILE:aerobull>")
endif()

# aerobull sitl: the vehicle's real-time loop (hw/) against the MuJoCo plant (sim/), with the
# servo emulators on pseudo-terminals. Included from scenarios/CMakeLists.txt once the
# `aerobull` target exists; needs hw/. The two-process form over the DDS link (`aerobull sitl
# --dds`, the PX4 stand-in, and `aerobull companion --dds`) needs hw/'s DDS link as well
# (cmake/Dds.cmake); without it both say so.
target_sources(aerobull PRIVATE app/companion_command.cpp)
if(TARGET aerobull_hw)
  # the sim <-> hw bridge: the only place that links both
  add_library(aerobull_sitl
    src/sitl/plant_pose_source.cpp
    src/sitl/plant_motor_publisher.cpp
    src/sitl/scenario_reference.cpp
    src/sitl/plant_stepper.cpp
    src/sitl/sitl_result.cpp
    src/sitl/sitl_rig.cpp
    src/sitl/servo_emulators.cpp
    src/sitl/wall_contact_detector.cpp
  )
  add_library(aerobull::sitl ALIAS aerobull_sitl)
  target_include_directories(aerobull_sitl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(aerobull_sitl PUBLIC aerobull::runner aerobull::hw
                        PRIVATE aerobull_warnings)

  target_link_libraries(aerobull PRIVATE aerobull::sitl aerobull::hw)
  target_compile_definitions(aerobull PRIVATE AEROBULL_WITH_HW=1)

  if(TARGET aerobull_hw_dds)
    # the two processes of a SITL over DDS: the PX4 stand-in (plant, emulators, PX4's topics)
    # and the companion (the loop with the DDS source and sink)
    add_library(aerobull_sitl_dds src/sitl/px4_standin.cpp src/sitl/companion_rig.cpp)
    add_library(aerobull::sitl_dds ALIAS aerobull_sitl_dds)
    target_link_libraries(aerobull_sitl_dds PUBLIC aerobull::sitl aerobull::hw_dds
                          PRIVATE aerobull_warnings)
    target_link_libraries(aerobull PRIVATE aerobull::sitl_dds)
    target_compile_definitions(aerobull PRIVATE AEROBULL_WITH_DDS=1)
  endif()
endif()

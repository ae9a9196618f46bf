# sim/ tests: they link the plant (MuJoCo) and, for the closed loop, the controller.
aerobull_add_test(NAME sim_model_test
  SOURCES model_test.cpp actuation_geometry_test.cpp mass_properties_test.cpp
          sim_test_support.cpp
  LIBS aerobull::sim LABELS fast)

aerobull_add_test(NAME sim_actuator_models_test
  SOURCES actuator_models_test.cpp
  LIBS aerobull::sim LABELS fast)

aerobull_add_test(NAME sim_fidelity_options_test
  SOURCES fidelity_options_test.cpp sim_test_support.cpp
  LIBS aerobull::sim LABELS fast)

aerobull_add_test(NAME sim_thrust_losses_test
  SOURCES thrust_losses_test.cpp sim_test_support.cpp
  LIBS aerobull::sim LABELS fast)

aerobull_add_test(NAME sim_plant_test
  SOURCES plant_test.cpp sim_test_support.cpp
  LIBS aerobull::sim LABELS fast)

aerobull_add_test(NAME sim_closed_loop_test
  SOURCES closed_loop_test.cpp closed_loop_support.cpp sim_test_support.cpp
  LIBS aerobull::sim aerobull::controller LABELS fast)

# Moving the plate 0 -> 0.18 m at the XL430's 1 mm/s takes ~180 s of simulated time.
aerobull_add_test(NAME sim_plate_shift_test
  SOURCES plate_shift_test.cpp closed_loop_support.cpp sim_test_support.cpp
  LIBS aerobull::sim aerobull::controller LABELS slow TIMEOUT 600)

# The shipped plant: the fidelity options every scenario starts from (models/MODEL_CARD.md,
# "The shipped plant"). A scenario's own `plant:` keys override these one by one;
# `plant: {base: ideal}` starts from the paper's ideal plant instead (every option off).
#
# Fitted on Case 1 only by
#   aerobull calibrate scenarios/calibration/case1_fidelity_fit.yaml
# (30 evaluations, cost 17.855 -> 11.0234); Case 2 is predicted with them, never fitted.
# Bounds and sources: sim/include/aerobull/sim/plant_option_bounds.hpp, MODEL_CARD.md.
plant:
  # AX-12A tilt drive (datasheet P-law, compliance margin 0.293 deg, backlash 0.5 deg assumed)
  tilt_drive: true
  tilt_stiffness_Nm_per_rad: 8.9091  # fitted, bounds [2.29, 36.6] (compliance slopes 128..8)
  # velocity differenced from the 120 Hz motion-capture pose, 20 Hz low-pass
  mocap_velocity: true
  # the rotors' real top speed: Omega_hover / Omega_max of the plant (the controller keeps 0.5)
  rotor_hover_speed_ratio: 0.55363  # fitted, bounds [0.5, 0.75]
  # vertical and horizontal offsets of the force points from the CoM (the controller's H(alpha)
  # does not know them, as on the vehicle)
  ee_tip_height_m: 0.021312         # fitted, bounds [-0.10, 0.10] m
  back_thrust_offset_m: -0.012321   # fitted, bounds [-0.03, 0.03] m

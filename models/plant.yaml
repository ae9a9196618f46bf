# The shipped plant: the fidelity options every scenario starts from (models/MODEL_CARD.md,
# "The shipped plant"). A scenario's own `plant:` keys override these one by one;
# `plant: {base: ideal}` starts from the paper's ideal plant instead (every option off).
#
# Fitted on Case 1 only by
#   aerobull calibrate scenarios/calibration/case1_fidelity_thrust_fit.yaml
# (59 evaluations, cost 55.93 -> 7.778, values below rounded to 5 digits); Case 2 is predicted
# with them, never fitted. The fit also had the lower coaxial rotors' thrust ratio free: it went
# to 1 (no loss), so that option stays off. Bounds and sources:
# sim/include/aerobull/sim/plant_option_bounds.hpp, MODEL_CARD.md.
plant:
  # AX-12A tilt drive (datasheet P-law, compliance margin 0.293 deg, backlash 0.5 deg assumed)
  tilt_drive: true
  tilt_stiffness_Nm_per_rad: 6.9652  # fitted, bounds [2.29, 36.6] (compliance slopes 128..8)
  # velocity differenced from the 120 Hz motion-capture pose, 20 Hz low-pass
  mocap_velocity: true
  # the rotors' real top speed: Omega_hover / Omega_max of the plant (the controller keeps 0.5)
  rotor_hover_speed_ratio: 0.59948  # fitted, bounds [0.5, 0.75]
  # vertical and horizontal offsets of the force points from the CoM (the controller's H(alpha)
  # does not know them, as on the vehicle)
  ee_tip_height_m: 0.019241         # fitted, bounds [-0.10, 0.10] m
  back_thrust_offset_m: -0.022950   # fitted, bounds [-0.03, 0.03] m
  # the plate's shadow on the back discs: its width (the paper gives none) and the thrust lost
  # per unit of shadowed disc area: 1.6-2.2 % of the back thrust in Case 2's pushes (l = 0),
  # under 0.4 % in Case 1's (l = 0.18 m)
  plate_width_m: 0.32311            # fitted, bounds [0.12, 0.45] m (the MJCF box: 0.12)
  plate_inflow_loss: 0.49264        # fitted, bounds [0, 1]

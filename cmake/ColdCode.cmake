# Code that runs once per command, per phase or per sweep point, never once per simulation step:
# the command line (CLI11), the scenario and grid loaders (yaml-cpp), the metrics and JSON
# outputs, the sweep, calibration, stability and analysis drivers, the model tools. It links
# aerobull_cold_code and so compiles at -O1 in the release build, in about 60 % of -O3's time
# (scripts/demo builds it from scratch; README "Set up"). What steps the plant (sim/, controller/,
# the runner, render/, hw/) keeps -O3. The figures do not change: GCC neither reassociates nor
# contracts floating-point operations without -ffast-math, and x86-64's baseline has no FMA, so
# every level computes the same doubles (the golden tests pass unchanged; the demo's outputs are
# byte-identical at -O1 and -O3).
add_library(aerobull_cold_code INTERFACE)
target_compile_options(aerobull_cold_code INTERFACE $<$<CONFIG:Release>:-O1>)

# The pure analysis library (scenarios/analysis.cmake) against answers known in closed form:
# no simulator linked.
aerobull_add_test(NAME analysis_test
  SOURCES statistics_test.cpp oscillation_test.cpp verdict_test.cpp modal_test.cpp
          jacobian_test.cpp
  LIBS aerobull::analysis LABELS fast)

# Pure analysis of recorded signals and linearized maps (oscillation figures, the four-valued
# verdict, modal analysis, central-difference Jacobians): Eigen and the standard library only,
# no simulator, so its tests check it against answers known in closed form. Included from
# CMakeLists.txt beside this file.
add_library(aerobull_analysis
  src/analysis/statistics.cpp
  src/analysis/oscillation.cpp
  src/analysis/verdict.cpp
  src/analysis/modal.cpp
  src/analysis/jacobian.cpp
)
add_library(aerobull::analysis ALIAS aerobull_analysis)
target_include_directories(aerobull_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aerobull_analysis PUBLIC Eigen3::Eigen PRIVATE aerobull_warnings aerobull_cold_code)
target_compile_features(aerobull_analysis PUBLIC cxx_std_17)

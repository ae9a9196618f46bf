# aerobull stability: the closed loop as a steppable object with snapshots (closed_loop.hpp) and
# its linearization over one control period with the modes of the result. Included from
# CMakeLists.txt beside this file once the `aerobull` target exists.
add_library(aerobull_stability
  src/stability/closed_loop.cpp
  src/stability/linearize.cpp
  src/stability/stability_json.cpp
)
add_library(aerobull::stability ALIAS aerobull_stability)
target_include_directories(aerobull_stability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aerobull_stability PUBLIC aerobull::runner aerobull::analysis
                      PRIVATE nlohmann_json::nlohmann_json aerobull_warnings aerobull_cold_code)

target_sources(aerobull PRIVATE app/stability_command.cpp)
target_link_libraries(aerobull PRIVATE aerobull::stability)

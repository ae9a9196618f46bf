# aerobull::process: starting child programs (argv, no shell, pipes, exit status). It lives in
# render/ because render/ is the lowest module that starts one (ffmpeg) and scenarios/ (gnuplot,
# Slurm tools) already depends on render/; it needs POSIX only, so render/ itself, which must not
# see controller/ or sim/, can use it, and nothing below gains a dependency.
add_library(aerobull_process src/child_process.cpp)
add_library(aerobull::process ALIAS aerobull_process)
target_include_directories(aerobull_process PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(aerobull_process PRIVATE aerobull_warnings)
target_compile_features(aerobull_process PUBLIC cxx_std_17)

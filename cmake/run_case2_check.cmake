# Included by the install and package tests (install_test.cmake, package_test.cmake): runs an
# installed or unpacked aerobull on Case 2 and fails the test unless it completed with a
# summary.json.
#   aerobull_check_runs_case2(<aerobull> <working directory> <output folder> <what, for messages>)
function(aerobull_check_runs_case2 exe work_dir out_dir what)
  execute_process(COMMAND ${exe} run case2 --out ${out_dir} --no-plots
                  WORKING_DIRECTORY ${work_dir} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  # 0 = all stable, 1 = completed with an unstable phase: both are results
  if(NOT (rc EQUAL 0 OR rc EQUAL 1) OR NOT EXISTS ${out_dir}/summary.json)
    message(FATAL_ERROR "${what} aerobull run case2 failed (${rc}):\n${out}\n${err}")
  endif()
endfunction()

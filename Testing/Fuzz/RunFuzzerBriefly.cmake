# ctest helper: runs the libFuzzer target for a few seconds over the regression inputs.
file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH})
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
    ${FUZZER} -max_total_time=20 -timeout=30 -rss_limit_mb=4096 -detect_leaks=0
    -print_final_stats=1
    ${SCRATCH} ${SEEDS}
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the fuzzer found a problem (exit code ${result}); see the log above")
endif()

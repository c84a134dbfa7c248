# ctest helper: runs the libFuzzer target for a few seconds over the regression inputs.
# The seed is fixed so that a run is repeatable. libFuzzer's own timeout lies above the reader's
# worst case (load budget AFM_FUZZ_BUDGET=5 s, then the worker is killed 30 s later): a slow
# input that the reader stops itself is not a finding; one that the reader does not stop is.
file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH})
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 AFM_FUZZ_BUDGET=5
    ${FUZZER} -seed=1 -max_total_time=20 -timeout=90 -rss_limit_mb=4096 -detect_leaks=0
    -print_final_stats=1
    ${SCRATCH} ${SEEDS}
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the fuzzer found a problem (exit code ${result}); see the log above")
endif()

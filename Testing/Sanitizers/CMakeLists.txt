# The C++ test suite of the meshing core built with AddressSanitizer (LeakSanitizer included)
# and UndefinedBehaviorSanitizer, as one ctest of the main build (label "sanitize"): the test
# configures, builds and runs that separate build, so a memory error, a leak or undefined
# behaviour anywhere in the core or its tests fails it. The random-surface property test runs
# its first 10 cases per family there (all 500 in the normal build).
set(AFM_SANITIZER_FLAGS "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(sanitizer_dir "${CMAKE_BINARY_DIR}/sanitizers")
add_test(NAME core.sanitizers
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/Filters/MeshingCore
    -DBINARY_DIR=${sanitizer_dir}
    -DFLAGS=${AFM_SANITIZER_FLAGS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunSanitizedTests.cmake)
# Its own build makes it the longest test: COST starts it first under ctest -j.
set_tests_properties(core.sanitizers PROPERTIES LABELS "sanitize" TIMEOUT 2400 COST 1200
  ENVIRONMENT "AFM_PROPERTY_CASES=10;ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

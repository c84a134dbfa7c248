# Fuzzing the reader's read path (see FuzzEntry.h).
#
# Two ways in:
# - Inside the project's build (Testing/CMakeLists.txt adds this directory): the plain regression
#   runner afm_fuzz_regressions, built with the project's compiler, and the ctest
#   reader.fuzz_regressions that runs every file of regressions/ through the read path. When
#   clang++ is installed, reader.fuzz_build also configures and builds this directory as its own
#   project with clang and runs the libFuzzer target over regressions/ for a few seconds.
# - As its own project, to fuzz (needs clang with libFuzzer):
#     cmake -S Testing/Fuzz -B /tmp/afm-fuzz -DCMAKE_CXX_COMPILER=clang++
#     cmake --build /tmp/afm-fuzz
#     ASAN_OPTIONS=detect_leaks=0 /tmp/afm-fuzz/fuzz_iges_reader -detect_leaks=0 -timeout=30 \
#       -rss_limit_mb=4096 -max_total_time=600 CORPUS_DIR Data/ Testing/Fuzz/regressions/
#   (libFuzzer adds new inputs to the first directory, so give it a scratch one first; add
#   -fork=1 -ignore_crashes=1 to keep going after a finding. See FuzzEntry.h for the
#   AFM_FUZZ_* environment variables.)
cmake_minimum_required(VERSION 3.16)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(AFMFuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "The fuzzer needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  include(CTest)
  find_package(OpenCASCADE REQUIRED)
  get_filename_component(AFM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
  include(${AFM_SOURCE_DIR}/cmake/AFMWarnings.cmake)
  # Our code is instrumented for coverage and checked by AddressSanitizer; OCCT comes from the
  # distribution and is not instrumented.
  add_compile_options(-fsanitize=address,fuzzer-no-link -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
  add_subdirectory(${AFM_SOURCE_DIR}/Readers/OCCT ${CMAKE_CURRENT_BINARY_DIR}/afm_occt_brep)

  add_executable(fuzz_iges_reader FuzzIGESReader.cxx FuzzEntry.cxx)
  target_link_libraries(fuzz_iges_reader PRIVATE afm_occt_brep)
  target_link_options(fuzz_iges_reader PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_iges_reader PRIVATE ${AFM_WARNING_FLAGS})
  set(AFM_FUZZ_TARGET fuzz_iges_reader)
else()
  set(AFM_SOURCE_DIR ${PROJECT_SOURCE_DIR})
endif()

add_executable(afm_fuzz_regressions RunFuzzRegressions.cxx FuzzEntry.cxx)
target_link_libraries(afm_fuzz_regressions PRIVATE afm_occt_brep)
target_compile_options(afm_fuzz_regressions PRIVATE ${AFM_WARNING_FLAGS})
target_include_directories(afm_fuzz_regressions PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

set(AFM_FUZZ_REGRESSIONS ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
add_test(NAME reader.fuzz_regressions COMMAND afm_fuzz_regressions ${AFM_FUZZ_REGRESSIONS})
# OCCT leaks (and a caught crash leaks what the abandoned frames held): no leak checking.
set_tests_properties(reader.fuzz_regressions PROPERTIES LABELS "reader" TIMEOUT 600
  ENVIRONMENT "AFM_FUZZ_BUDGET=60;ASAN_OPTIONS=detect_leaks=0")

if(AFM_FUZZ_TARGET)
  # A few seconds of fuzzing from the regressions; new inputs go to a scratch directory.
  add_test(NAME fuzz.short_run COMMAND ${CMAKE_COMMAND}
    -DFUZZER=$<TARGET_FILE:fuzz_iges_reader> -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch-corpus
    -DSEEDS=${AFM_FUZZ_REGRESSIONS} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzerBriefly.cmake)
  set_tests_properties(fuzz.short_run PROPERTIES LABELS "reader;fuzz" TIMEOUT 300)
else()
  find_program(AFM_CLANGXX NAMES clang++ clang++-14)
  if(AFM_CLANGXX)
    # Builds this directory as its own clang project and runs its tests there (the regressions
    # under AddressSanitizer, then fuzz.short_run).
    add_test(NAME reader.fuzz_build COMMAND ${CMAKE_CTEST_COMMAND}
      --build-and-test ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/clang-fuzz
      --build-generator ${CMAKE_GENERATOR}
      --build-options -DCMAKE_CXX_COMPILER=${AFM_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
        -DOpenCASCADE_DIR=${OpenCASCADE_DIR}
      --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
    set_tests_properties(reader.fuzz_build PROPERTIES LABELS "reader;fuzz" TIMEOUT 1200 COST 300)
  endif()
endif()

# afm_threads: parallelFor and the thread count, the one place the core starts threads for
# data-parallel work (the solid pool of ../Pipeline has its own monitor loop).
add_library(afm_threads ParallelFor.cxx)
target_include_directories(afm_threads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afm_threads PUBLIC Threads::Threads)
target_compile_options(afm_threads PRIVATE ${AFM_WARNING_FLAGS})

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  afm_add_gtest(afm_threads_tests SOURCES Testing/TestParallelFor.cxx LIBS afm_threads)
endif()

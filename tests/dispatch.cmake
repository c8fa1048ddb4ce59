# The vector clones of the hot loops (GRN_VECTOR_CLONES, src/internal.h) must
# not change a single bit of any result. tests/dispatch/dispatch_state.c is
# built twice, against the library and against a copy of it compiled without
# the clones, and test dispatch_same_state compares the two outputs (the exact
# state of the Y after stepping it with every integrator that has clones,
# in both models, dense and sleeping; with AVX-512 dense runs take the
# two-pass Hertz loop where the baseline takes the grouped one, so that pair
# is compared too). On a CPU without AVX2 both run the baseline loops and the
# test shows nothing; CI machines have AVX-512.
# Not in the coverage build (the second copy of the library would count
# its lines twice).
if(NOT GRN_DISPATCH OR GRN_COVERAGE)
  return()
endif()
add_library(granular_baseline STATIC EXCLUDE_FROM_ALL ${GRN_SOURCES})
target_include_directories(granular_baseline
  PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(granular_baseline PRIVATE GRN_BUILDING_SHARED)
set_target_properties(granular_baseline PROPERTIES C_VISIBILITY_PRESET hidden)
target_link_libraries(granular_baseline PRIVATE granular_flags)
if(GRN_LIBM)
  target_link_libraries(granular_baseline PUBLIC ${GRN_LIBM})
endif()
if(Threads_FOUND)
  target_link_libraries(granular_baseline PUBLIC Threads::Threads)
endif()

set(_grn_dispatch_src "${CMAKE_CURRENT_SOURCE_DIR}/dispatch/dispatch_state.c")
add_executable(dispatch_state ${_grn_dispatch_src})
target_link_libraries(dispatch_state PRIVATE ${GRN_TEST_LIBRARY} granular_flags)
add_executable(dispatch_state_baseline ${_grn_dispatch_src})
target_link_libraries(dispatch_state_baseline PRIVATE granular_baseline granular_flags)
add_test(NAME dispatch_same_state
  COMMAND ${CMAKE_COMMAND} -DCLONES=$<TARGET_FILE:dispatch_state>
          -DBASELINE=$<TARGET_FILE:dispatch_state_baseline>
          -P "${CMAKE_CURRENT_SOURCE_DIR}/dispatch/compare.cmake")
set_tests_properties(dispatch_same_state PROPERTIES TIMEOUT 300)

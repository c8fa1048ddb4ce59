# Every tests/test_*.c is one cmocka program and one ctest test.
file(GLOB GRN_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.c")

add_library(grn_test_support INTERFACE)
target_include_directories(grn_test_support INTERFACE ${CMOCKA_INCLUDE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grn_test_support INTERFACE ${CMOCKA_LIBRARY} granular_flags)

if(GRN_BUILD_STATIC)
  set(GRN_TEST_LIBRARY granular_static)
else()
  set(GRN_TEST_LIBRARY granular)
endif()

foreach(src IN LISTS GRN_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${GRN_TEST_LIBRARY} grn_test_support)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endforeach()

# test_alloc_failure intercepts the library's allocations (GNU ld / lld --wrap).
if(TARGET test_alloc_failure)
  target_link_options(test_alloc_failure PRIVATE
    "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free")
endif()

include("${CMAKE_CURRENT_SOURCE_DIR}/readme.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/bad_input.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/api_docs.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/dispatch.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/examples.cmake")

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake")
  include("${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake")
endif()

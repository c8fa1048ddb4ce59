# Every examples/*.c is one program of the same name.
file(GLOB GRN_EXAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.c")
foreach(src IN LISTS GRN_EXAMPLE_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE granular::granular granular_flags)
endforeach()
# bench_chain's floor is compiled with the library's vector clones
if(GRN_DISPATCH)
  target_compile_definitions(bench_chain PRIVATE GRN_DISPATCH)
endif()

# Every examples/*.c is one program of the same name, installed into bin/
# with a man page made from its --help (cmake/help_to_man.cmake).
file(GLOB GRN_EXAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.c")
set(GRN_EXAMPLE_PROGRAMS)
foreach(src IN LISTS GRN_EXAMPLE_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE granular::granular granular_flags)
  if(MINGW)
    target_compile_definitions(${name} PRIVATE __USE_MINGW_ANSI_STDIO=1) # %zu in messages
  endif()
  list(APPEND GRN_EXAMPLE_PROGRAMS ${name})
endforeach()
# bench_chain's floor is compiled with the library's vector clones
if(GRN_DISPATCH)
  target_compile_definitions(bench_chain PRIVATE GRN_DISPATCH)
endif()
set(GRN_EXAMPLE_PROGRAMS ${GRN_EXAMPLE_PROGRAMS} PARENT_SCOPE)

# Installed, a program finds the library in the prefix's libdir beside its
# bin/ whatever the prefix (and without LD_LIBRARY_PATH).
if(UNIX AND NOT APPLE)
  file(RELATIVE_PATH _grn_bin_to_lib "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
  set_target_properties(${GRN_EXAMPLE_PROGRAMS} PROPERTIES
    INSTALL_RPATH "$ORIGIN/${_grn_bin_to_lib}")
endif()
install(TARGETS ${GRN_EXAMPLE_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The man pages: each program's --help turned into roff when it is built
# (not when cross-compiling: the programs cannot run on the build machine).
if(NOT CMAKE_CROSSCOMPILING)
  set(_grn_man_pages)
  foreach(name IN LISTS GRN_EXAMPLE_PROGRAMS)
    set(_page "${CMAKE_CURRENT_BINARY_DIR}/man/${name}.1")
    add_custom_command(OUTPUT "${_page}"
      COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:${name}>" "-DNAME=${name}"
              "-DVERSION=${PROJECT_VERSION}" "-DOUTPUT=${_page}"
              -P "${PROJECT_SOURCE_DIR}/cmake/help_to_man.cmake"
      DEPENDS ${name} "${PROJECT_SOURCE_DIR}/cmake/help_to_man.cmake"
      COMMENT "Man page ${name}.1 from ${name} --help"
      VERBATIM)
    list(APPEND _grn_man_pages "${_page}")
  endforeach()
  add_custom_target(man_pages ALL DEPENDS ${_grn_man_pages})
  install(FILES ${_grn_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

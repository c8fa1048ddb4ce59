# libFuzzer targets (README.md). Each links its own copy of the library,
# compiled with coverage instrumentation and AddressSanitizer and
# UndefinedBehaviorSanitizer, which make every error abort.
if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GRN_FUZZ needs Clang, which ships libFuzzer; the C compiler is "
                      "${CMAKE_C_COMPILER_ID} (configure with CC=clang)")
endif()

set(GRN_FUZZ_SANITIZERS -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
set(GRN_FUZZ_LINK -fsanitize=fuzzer,address,undefined)

include(CheckCSourceCompiles)
set(CMAKE_REQUIRED_LINK_OPTIONS ${GRN_FUZZ_LINK})
check_c_source_compiles([=[
#include <stddef.h>
#include <stdint.h>
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { (void)data; (void)size; return 0; }
]=] GRN_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT GRN_HAVE_LIBFUZZER)
  message(FATAL_ERROR "GRN_FUZZ: Clang cannot link with -fsanitize=fuzzer,address,undefined "
                      "(Debian: apt-get install libclang-rt-<version>-dev)")
endif()

# The library, instrumented.
file(GLOB GRN_FUZZ_LIBRARY_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*.c")
add_library(granular_fuzz STATIC ${GRN_FUZZ_LIBRARY_SOURCES})
target_include_directories(granular_fuzz
  PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(granular_fuzz PRIVATE GRN_BUILDING_SHARED)
if(GRN_DISPATCH)
  target_compile_definitions(granular_fuzz PRIVATE GRN_DISPATCH)
endif()
set_target_properties(granular_fuzz PROPERTIES C_VISIBILITY_PRESET hidden)
target_compile_options(granular_fuzz PRIVATE ${GRN_FUZZ_SANITIZERS})
target_link_libraries(granular_fuzz PRIVATE granular_flags)
if(GRN_LIBM)
  target_link_libraries(granular_fuzz PUBLIC m)
endif()
if(Threads_FOUND)
  target_link_libraries(granular_fuzz PUBLIC Threads::Threads)
endif()

# What the targets share: reading the input, reporting, laws and networks.
add_library(grn_fuzz_support STATIC
  fuzz_input.c fuzz_check.c fuzz_laws.c fuzz_networks.c)
target_compile_options(grn_fuzz_support PUBLIC ${GRN_FUZZ_SANITIZERS})
target_link_libraries(grn_fuzz_support PUBLIC granular_fuzz granular_flags)

# The seed replays are tests even when the cmocka suite is not configured.
enable_testing()

set(GRN_FUZZ_TARGETS fuzz_network fuzz_sim fuzz_scene fuzz_diff fuzz_restitution fuzz_linear
    fuzz_solitary)
foreach(name IN LISTS GRN_FUZZ_TARGETS)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE grn_fuzz_support)
  target_link_options(${name} PRIVATE ${GRN_FUZZ_LINK})

  # Not fuzzing (open-ended), only a replay of the seed inputs, each run once.
  file(GLOB _grn_fuzz_seeds CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}/*")
  if(_grn_fuzz_seeds)
    add_test(NAME ${name}_seeds COMMAND ${name} ${_grn_fuzz_seeds})
    set_tests_properties(${name}_seeds PROPERTIES TIMEOUT 300)
  endif()
endforeach()
target_sources(fuzz_scene PRIVATE fuzz_theory.c) # its formula checks

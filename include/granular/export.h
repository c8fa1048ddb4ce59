/**
 * @file export.h
 * @brief Symbol visibility for the public API.
 *
 * The library is compiled with hidden visibility; only declarations marked
 * GRN_API are exported, and every one of them carries the `grn_` prefix.
 *
 * On Windows a program using the DLL imports its declarations
 * (`__declspec(dllimport)`, which the exported variables such as
 * grn_integrator_verlet need); a program linking the static library
 * defines GRN_STATIC (the CMake target granular::granular_static does).
 */
#ifndef GRANULAR_EXPORT_H
#define GRANULAR_EXPORT_H

#if defined(_WIN32)
#  if defined(GRN_BUILDING_SHARED)
#    define GRN_API __declspec(dllexport)
#  elif defined(GRN_STATIC)
#    define GRN_API
#  else
#    define GRN_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) || defined(__clang__)
#  define GRN_API __attribute__((visibility("default")))
#else
#  define GRN_API
#endif

#endif

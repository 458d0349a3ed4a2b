#pragma once
/// \file config.hpp  Header-only by default; this project's own programs compile the heavy parts once.
///
/// Users include the headers and need nothing else: every function is inline, every template
/// instantiates where it is used. With TDFLUTTER_SEPARATE_COMPILATION defined (this project's
/// tests, samples and benchmarks, through the internal target tdflutter_instances), the heavy
/// non-template functions (grid generation, metrics, damping fits, …) are only declared, and the
/// passage solvers and study stages of the paper's flow models are declared `extern template`;
/// samples/common/instances/, compiled with TDFLUTTER_COMPILE_DEFINITIONS as well, defines
/// them all once. The arithmetic is the same code either way.
///
/// A heavy function is written
///   [[nodiscard]] TDFLUTTER_INLINE result f(arguments)
///   #if TDFLUTTER_DEFINITIONS
///   { … }
///   #else
///   ;
///   #endif
///
/// Most of the time of a program's unit that includes the study headers was parsing such bodies
/// and instantiating the templates they use (a sample's compile 8.7 s with every body, 5.3 s
/// without), so every non-template function above the kernels is written this way; the small
/// functions the kernels call in their loops (core, flux, adi, bc, motion) stay inline, and so do
/// four small helpers the render module calls (it compiles in the declaration view and links no
/// definitions): io::temporary_for and publish, study::steady_surface_pressure and speed_tag.
/// The case file's functions (toml++) test TDFLUTTER_CASE_FILE_DEFINITIONS instead: their unit,
/// in the programs' library that links toml++, defines TDFLUTTER_COMPILE_CASE_FILE_DEFINITIONS.

#if defined(TDFLUTTER_SEPARATE_COMPILATION)
#define TDFLUTTER_INLINE
#if defined(TDFLUTTER_COMPILE_DEFINITIONS)
#define TDFLUTTER_DEFINITIONS 1
#else
#define TDFLUTTER_DEFINITIONS 0
#endif
#if defined(TDFLUTTER_COMPILE_CASE_FILE_DEFINITIONS)
#define TDFLUTTER_CASE_FILE_DEFINITIONS 1
#else
#define TDFLUTTER_CASE_FILE_DEFINITIONS 0
#endif
#else
#define TDFLUTTER_INLINE inline
#define TDFLUTTER_DEFINITIONS 1
#define TDFLUTTER_CASE_FILE_DEFINITIONS 1
#endif

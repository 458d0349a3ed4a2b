cmake_minimum_required(VERSION 3.23)
project(tdflutter VERSION 0.1.0
        DESCRIPTION "Header-only time-domain flutter analysis of supersonic cascades (ADI Euler)"
        LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(TDFLUTTER_BUILD_TESTS   "Build the test suite"        ${PROJECT_IS_TOP_LEVEL})
option(TDFLUTTER_BUILD_SAMPLES "Build the sample programs"   ${PROJECT_IS_TOP_LEVEL})
option(TDFLUTTER_BUILD_BENCH   "Build the benchmarks"        ${PROJECT_IS_TOP_LEVEL})
option(TDFLUTTER_BUILD_RENDER  "Build the OSMesa/OpenCV renderer (optional)" ${PROJECT_IS_TOP_LEVEL})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# ---- compiles through ccache when it is installed (scripts/setup.sh installs it) -------------
# A clone compiles what another clone of the same sources on this machine already compiled from
# the cache: paths are taken relative to the source tree (base_dir), the precompiled headers are
# cacheable (pch_defines, time_macros), and a file's mtime from a fresh checkout does not count.
# The compiler still runs on every unit the cache has not seen (a cold cache: CI's clean machine);
# depend mode keys a unit on the headers the compiler's own -MD list names, so that a miss costs
# the compile and not also a second, preprocessing run (5.8 s → 5.2 s for a sample, 5.2 s bare),
# and the inode cache hashes each file once, not once a unit: the 320 MB precompiled header took
# 1.1 s to hash for every unit that includes it (a hit 1.2 s, 0.04 s with the inode cache).
option(TDFLUTTER_CCACHE "Compile this project's own programs through ccache when it is found" ON)
if(PROJECT_IS_TOP_LEVEL AND TDFLUTTER_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(TDFLUTTER_CCACHE_PROGRAM ccache)
  if(TDFLUTTER_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 CCACHE_DEPEND=1
        CCACHE_INODECACHE=1 CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${TDFLUTTER_CCACHE_PROGRAM})
    message(STATUS "tdflutter: compiling through ${TDFLUTTER_CCACHE_PROGRAM} (TDFLUTTER_CCACHE=OFF compiles directly)")
  endif()
endif()

# ---- the library: header-only INTERFACE target ------------------------------------------------
add_library(tdflutter INTERFACE)
add_library(tdflutter::tdflutter ALIAS tdflutter)
target_include_directories(tdflutter INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tdflutter INTERFACE cxx_std_20)
target_link_libraries(tdflutter INTERFACE Eigen3::Eigen Threads::Threads)

install(TARGETS tdflutter EXPORT tdflutterTargets)
install(DIRECTORY include/tdflutter DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT tdflutterTargets NAMESPACE tdflutter::
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/tdflutter)

# An optional header-only component tdflutter::<name> on top of the core, linking `dependency`,
# installed with its own export set (tdflutter<Exports>Targets.cmake, included by the package
# config when its dependency is found).
function(tdflutter_component name exports dependency)
  add_library(tdflutter_${name} INTERFACE)
  add_library(tdflutter::${name} ALIAS tdflutter_${name})
  set_target_properties(tdflutter_${name} PROPERTIES EXPORT_NAME ${name})
  target_link_libraries(tdflutter_${name} INTERFACE tdflutter::tdflutter ${dependency})
  install(TARGETS tdflutter_${name} EXPORT tdflutter${exports}Targets)
  install(EXPORT tdflutter${exports}Targets NAMESPACE tdflutter:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/tdflutter)
endfunction()

# ---- tdflutter::case_file: the TOML case files ----------------------------------------------
find_package(tomlplusplus 3 QUIET)
if(tomlplusplus_FOUND)
  tdflutter_component(case_file CaseFile tomlplusplus::tomlplusplus)
else()
  message(STATUS "tdflutter: case files disabled (needs toml++: apt-get install libtomlplusplus-dev)")
endif()
# ---- tdflutter::mpi: a whole row's passages across processes ---------------------------------
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  tdflutter_component(mpi Mpi MPI::MPI_CXX)
  message(STATUS "tdflutter: MPI on (${MPIEXEC_EXECUTABLE}, MPI ${MPI_CXX_VERSION}): tdflutter wheel runs across processes")
else()
  message(STATUS "tdflutter: MPI off: the wheel runs on one process (for mpirun -np P tdflutter wheel: "
                 "apt-get install libopenmpi-dev openmpi-bin, or bash scripts/setup.sh as root)")
endif()
configure_package_config_file(cmake/tdflutterConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tdflutterConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/tdflutter)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tdflutterConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/tdflutterConfig.cmake ${PROJECT_BINARY_DIR}/tdflutterConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/tdflutter)

# ---- flags for this project's own programs (never put on the library target) -----------------
add_library(tdflutter_build_flags INTERFACE)
target_compile_options(tdflutter_build_flags INTERFACE -Wall -Wextra -Wpedantic)
include(CheckCXXCompilerFlag)
# The instruction set of this project's programs: this CPU's by default. Another value (e.g.
# x86-64-v3, AVX2 + FMA) builds programs for other machines, or for tools that cannot run this
# CPU's instructions (valgrind 3.19 stops at AVX-512; bench/roofline.sh).
set(TDFLUTTER_MARCH "native" CACHE STRING "-march= of the project's own programs (native, x86-64-v3, ...)")
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  check_cxx_compiler_flag(-march=${TDFLUTTER_MARCH} TDFLUTTER_HAS_MARCH_NATIVE)
  if(TDFLUTTER_HAS_MARCH_NATIVE)
    # GCC 12 reports -W(maybe-)uninitialized inside its own avx512fintrin.h (_mm512_undefined_*)
    # once Eigen's AVX-512 kernels are inlined: a known false positive of that header, so these
    # two warnings are off only in native builds; debug and sanitizer builds keep them. On a CPU
    # without AVX-512, GCC notes (-Wpsabi) that the 8-wide lane type, passed by value, would be
    # passed differently by code built with AVX-512: every unit here is built with the same
    # -march, so the note is about an ABI no call of ours crosses.
    target_compile_options(tdflutter_build_flags INTERFACE -march=${TDFLUTTER_MARCH} -Wno-maybe-uninitialized -Wno-uninitialized
                           -Wno-psabi)
  elseif(NOT TDFLUTTER_MARCH STREQUAL "native")
    message(FATAL_ERROR "tdflutter: the compiler does not accept -march=${TDFLUTTER_MARCH} (TDFLUTTER_MARCH)")
  endif()
endif()
# No FMA contraction: GCC fuses a*b + c where inlining happens to put them together, so the same
# header compiled in two units (the CLI's precompiled instances, a user's header-only program)
# rounded differently — on AVX-512 the flat plate's neutral damping ratio differed in its 8th
# digit. Without contraction the round-off is the source's, in every unit; the step costs
# 0–5 % more (bench_step, 199 × 22).
check_cxx_compiler_flag(-ffp-contract=off TDFLUTTER_HAS_FP_CONTRACT)
if(TDFLUTTER_HAS_FP_CONTRACT)
  target_compile_options(tdflutter_build_flags INTERFACE -ffp-contract=off)
endif()

# The programs' own units (samples, tests, the command line) orchestrate: the kernels they run
# come -O3 from tdflutter_instances below. At -O1 they compile in about three quarters of the
# time, and the outputs are the same (the flat plate's summary.json and CSVs byte-identical, the
# tests' run time unchanged; 2026-12-22). The command line's unit: 23.9 -> 13.8 s, its main job
# as fast (12.30 s against 12.31, means of 3, interleaved; 2026-12-24). The render module stays
# at the build type's level, with a unit of its own.
set(TDFLUTTER_PROGRAM_OPTIONS "")
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
  set(TDFLUTTER_PROGRAM_OPTIONS -O1)
endif()

# What the programs of this project share, compiled once (samples/common/instances/): with
# TDFLUTTER_SEPARATE_COMPILATION the headers only declare the heavy functions and the shared
# template instances (core/config.hpp). Internal: not installed; users of the headers are
# header-only.
if(TDFLUTTER_BUILD_TESTS OR TDFLUTTER_BUILD_SAMPLES OR TDFLUTTER_BUILD_BENCH)
  set(units samples/common/instances/kernels.cpp samples/common/instances/euler_implicit.cpp samples/common/instances/bdf2.cpp
            samples/common/instances/mode_fits.cpp)
  add_library(tdflutter_instances STATIC ${units})
  target_link_libraries(tdflutter_instances PUBLIC tdflutter::tdflutter tdflutter_build_flags)
  target_compile_definitions(tdflutter_instances PUBLIC TDFLUTTER_SEPARATE_COMPILATION)
  # The non-template definitions once, in the kernels' unit.
  set_source_files_properties(samples/common/instances/kernels.cpp PROPERTIES COMPILE_DEFINITIONS TDFLUTTER_COMPILE_DEFINITIONS)
  # The case file's, for the programs that read case files: they link this instead of
  # tdflutter::case_file.
  if(TARGET tdflutter::case_file)
    add_library(tdflutter_case_file_instances STATIC samples/common/instances/case_file.cpp)
    target_link_libraries(tdflutter_case_file_instances PUBLIC tdflutter_instances tdflutter::case_file)
    target_compile_definitions(tdflutter_case_file_instances PRIVATE TDFLUTTER_COMPILE_CASE_FILE_DEFINITIONS)
  endif()
  # The library's declarations, parsed once for the programs' units (samples and tests reuse it:
  # tdflutter_program_unit(<target>)). A sample's unit took 5.2 s, 2.2 s with it. It is built at
  # the programs' level, which its users must share: GCC takes a precompiled header's optimization
  # settings with it (the -O3 command line built with it had 501 kB of text instead of 593), so the
  # -O3 units (the render module, the timing benchmarks) parse for themselves.
  # The case file and GoogleTest stay out: their defines would have to be every user's.
  add_library(tdflutter_programs_pch OBJECT samples/common/precompiled.cpp)
  target_link_libraries(tdflutter_programs_pch PUBLIC tdflutter_instances)
  target_compile_options(tdflutter_programs_pch PRIVATE ${TDFLUTTER_PROGRAM_OPTIONS})
  target_precompile_headers(tdflutter_programs_pch PRIVATE <tdflutter/tdflutter.hpp>)
  # A program's own unit: at the programs' level and with their precompiled header, together,
  # since the header is only valid at its own level.
  function(tdflutter_program_unit target)
    target_compile_options(${target} PRIVATE ${TDFLUTTER_PROGRAM_OPTIONS})
    target_precompile_headers(${target} REUSE_FROM tdflutter_programs_pch)
    # The instances' objects first on the link line. An inline function that both they (-O3) and
    # this unit (-O1, where it is not inlined) emit is one COMDAT group, which the linker takes
    # from the first object that has it. Without this the program's -O1 copies ran: the slip
    # wall's pressure, for one, at every wall node in every step (the flat plate's main job ran
    # 3-4 % slower with the command line at -O1).
    target_link_options(${target} PRIVATE $<TARGET_OBJECTS:tdflutter_instances>)
  endfunction()
endif()

# The renderer first: samples and tests use tdflutter::render when it is there.
set(TDFLUTTER_HAS_RENDER OFF)
if(TDFLUTTER_BUILD_RENDER)
  add_subdirectory(render)
endif()
if(TDFLUTTER_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(TDFLUTTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TDFLUTTER_BUILD_BENCH)
  add_subdirectory(bench)
endif()

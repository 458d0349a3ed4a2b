# Installs tdflutter into a scratch prefix and builds tests/downstream against it, the way a
# user's project would (find_package(tdflutter CONFIG REQUIRED)); then builds the same consumer
# with add_subdirectory on the source tree, where tdflutter is not the top-level project and so
# builds no tests, samples or benchmarks of its own.
set(lib_build "${WORK_DIR}/library-build")
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
set(subdirectory_build "${WORK_DIR}/subdirectory-build")
file(REMOVE_RECURSE "${lib_build}" "${prefix}" "${consumer_build}" "${subdirectory_build}" "${WORK_DIR}/library")

function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

run_step(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${lib_build}" -G "${GENERATOR}" -DCMAKE_INSTALL_PREFIX=${prefix}
         -DTDFLUTTER_BUILD_TESTS=OFF -DTDFLUTTER_BUILD_SAMPLES=OFF -DTDFLUTTER_BUILD_BENCH=OFF -DTDFLUTTER_BUILD_RENDER=OFF)
run_step(${CMAKE_COMMAND} --install "${lib_build}")
# Through ccache when the main build is (its settings as the top-level CMakeLists.txt's, passed
# down to the compiles in the environment).
if(CCACHE)
  set(ENV{CCACHE_BASEDIR} "${SOURCE_DIR}")
  set(ENV{CCACHE_NOHASHDIR} 1)
  set(ENV{CCACHE_DEPEND} 1)
  set(ENV{CCACHE_INODECACHE} 1)
  set(ENV{CCACHE_SLOPPINESS} "pch_defines,time_macros,include_file_mtime,include_file_ctime")
endif()
run_step(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/downstream" -B "${consumer_build}" -G "${GENERATOR}"
         -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE}"
         # The CLI's instruction set and contraction (the same round-off), and a user's strictest
         # warnings as errors: the installed headers compile clean under them. The three warnings
         # off are those the project's own native builds turn off (top-level CMakeLists.txt).
         "-DCMAKE_CXX_FLAGS=-march=${MARCH} -ffp-contract=off -Wall -Wextra -Wpedantic -Werror -Wno-maybe-uninitialized -Wno-uninitialized -Wno-psabi")
run_step(${CMAKE_COMMAND} --build "${consumer_build}")
run_step("${consumer_build}/consumer")
# The flat-plate analysis from the installed headers against the command line's on the same
# case (CLI_SUMMARY: the summary.json of the test cli.flutter.runs, a fixture of this one): the
# two must be the same file.
run_step("${consumer_build}/flat_plate_analysis" "${WORK_DIR}/library")
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/library/summary.json" "${CLI_SUMMARY}"
                RESULT_VARIABLE different)
if(different)
  file(READ "${WORK_DIR}/library/summary.json" a)
  file(READ "${CLI_SUMMARY}" b)
  message(FATAL_ERROR "summary.json differs between the library program and the command line:\n${a}\n${b}")
endif()
message(STATUS "the installed library's flat-plate analysis and the command line wrote the same summary.json")
run_step(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/downstream" -B "${subdirectory_build}" -G "${GENERATOR}"
         -DTDFLUTTER_SOURCE_DIR=${SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release)
run_step(${CMAKE_COMMAND} --build "${subdirectory_build}")
run_step("${subdirectory_build}/consumer")
message(STATUS "downstream consumer built and ran against ${prefix} and through add_subdirectory")

# Installs tdflutter into a scratch prefix and builds tests/downstream against it, the way a
# user's project would (find_package(tdflutter CONFIG REQUIRED)); then builds the same consumer
# with add_subdirectory on the source tree, where tdflutter is not the top-level project and so
# builds no tests, samples or benchmarks of its own.
set(lib_build "${WORK_DIR}/library-build")
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
set(subdirectory_build "${WORK_DIR}/subdirectory-build")
file(REMOVE_RECURSE "${lib_build}" "${prefix}" "${consumer_build}" "${subdirectory_build}")

function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

run_step(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${lib_build}" -G "${GENERATOR}" -DCMAKE_INSTALL_PREFIX=${prefix}
         -DTDFLUTTER_BUILD_TESTS=OFF -DTDFLUTTER_BUILD_SAMPLES=OFF -DTDFLUTTER_BUILD_BENCH=OFF -DTDFLUTTER_BUILD_RENDER=OFF)
run_step(${CMAKE_COMMAND} --install "${lib_build}")
run_step(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/downstream" -B "${consumer_build}" -G "${GENERATOR}"
         -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run_step(${CMAKE_COMMAND} --build "${consumer_build}")
run_step("${consumer_build}/consumer")
run_step(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/downstream" -B "${subdirectory_build}" -G "${GENERATOR}"
         -DTDFLUTTER_SOURCE_DIR=${SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release)
run_step(${CMAKE_COMMAND} --build "${subdirectory_build}")
run_step("${subdirectory_build}/consumer")
message(STATUS "downstream consumer built and ran against ${prefix} and through add_subdirectory")

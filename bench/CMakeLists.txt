# Memory per grid point needs no benchmark library. It times nothing, and the group it runs is
# the instances' (-O3): its own unit is at the programs' level with their precompiled header.
add_executable(bench_memory bench_memory.cpp)
target_link_libraries(bench_memory PRIVATE tdflutter_instances)
tdflutter_program_unit(bench_memory)

# Steps per forced cycle (implicit vs an explicit scheme's Courant limit) for bench/peers. The
# cycle it times is the instances' group (-O3), so its own unit is at the programs' level.
add_executable(peer_cascade_steps peer_cascade_steps.cpp)
target_link_libraries(peer_cascade_steps PRIVATE tdflutter_instances)
tdflutter_program_unit(peer_cascade_steps)

# The flat-plate passage grid as an OpenFOAM polyMesh, for bench/peers/openfoam_passage.sh.
if(TARGET tdflutter::case_file)
  add_executable(passage_foam_mesh peers/passage_foam_mesh.cpp)
  target_link_libraries(passage_foam_mesh PRIVATE tdflutter_case_file_instances)
  tdflutter_program_unit(passage_foam_mesh)  # a writer: times nothing
  # The writer checks its own mesh (6 faces a cell, periodic partners a gap apart) and prints its
  # counts only if they hold: 101 x 14 nodes, 100 x 13 cells, the wake's 16 face pairs merged.
  if(TDFLUTTER_BUILD_TESTS)
    add_test(NAME bench.passage_foam_mesh.writes_a_closed_periodic_mesh
             COMMAND passage_foam_mesh ${PROJECT_SOURCE_DIR}/tests/cases/small_flat_plate.toml ${CMAKE_CURRENT_BINARY_DIR}/foam_small)
    set_tests_properties(bench.passage_foam_mesh.writes_a_closed_periodic_mesh PROPERTIES
                         PASS_REGULAR_EXPRESSION "1300 cells, 5297 faces .2503 interior. blade 68, inlet 4, outlet 26, periodic 48 . 48.")
  endif()
endif()

find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "tdflutter: benchmarks disabled (needs Google Benchmark: apt-get install libbenchmark-dev)")
  return()
endif()
# `bench_step count …` advances the deforming channel a given number of steps, counted under
# valgrind by bench/roofline.sh (flops and bytes per point per step): the counted code is the
# timed code, compiled once (a count_step program of its own compiled the channel's solvers again).
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE tdflutter_instances benchmark::benchmark)

# The roofs: this core's FMA peak and each memory level's bandwidth (STREAM copy and triad).
add_executable(bench_roofline bench_roofline.cpp)
target_link_libraries(bench_roofline PRIVATE tdflutter_build_flags benchmark::benchmark)

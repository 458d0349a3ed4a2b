# Memory per grid point needs no benchmark library.
add_executable(bench_memory bench_memory.cpp)
target_link_libraries(bench_memory PRIVATE tdflutter_instances)

# Steps per forced cycle (implicit vs an explicit scheme's Courant limit) for bench/peers.
add_executable(peer_cascade_steps peer_cascade_steps.cpp)
target_link_libraries(peer_cascade_steps PRIVATE tdflutter_instances)

find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "tdflutter: benchmarks disabled (needs Google Benchmark: apt-get install libbenchmark-dev)")
  return()
endif()
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE tdflutter_instances benchmark::benchmark)

# Every public header must compile on its own: one generated translation unit per header, at -O0
# (a parse and include check, not code generation; the programs compile the code optimized), in
# the declaration view of TDFLUTTER_SEPARATE_COMPILATION (core/config.hpp). The definitions are
# compiled with every header by samples/common/instances.cpp, and header-only (the users' mode)
# by the umbrella check below and the downstream consumer.
file(GLOB_RECURSE tdflutter_headers RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/tdflutter/*.hpp)
if(NOT TARGET tdflutter::case_file)
  list(FILTER tdflutter_headers EXCLUDE REGEX "^tdflutter/case_file/")
endif()
if(NOT TARGET tdflutter::mpi)
  list(FILTER tdflutter_headers EXCLUDE REGEX "^tdflutter/mpi/")
endif()
# The standard and Eigen headers every unit has precompiled (below).
set(precompiled_headers <Eigen/Dense> <algorithm> <array> <atomic> <chrono> <cmath> <complex> <concepts> <cstdint>
    <cstdio> <cstring> <filesystem> <fstream> <functional> <memory> <mutex> <numbers> <numeric> <optional> <span>
    <sstream> <string> <string_view> <thread> <utility> <vector>)
# A header B whose text opens another header H's unit is checked alone there: when B is H's first
# include and H has nothing before it but comments, `#pragma once` and precompiled includes (no-ops
# after the precompiled header), H's unit compiles B's text first, after the same precompiled
# header, exactly as B's own unit would. Such a B needs no unit of its own (a third of the header
# units' compile time). Headers open with a header they include (marked "First:") so that one
# unit checks a chain of them: tdflutter.hpp → study/run_folder → files → flutter_analysis →
# error_estimate → frequency_domain → influence_sweep → cascade/influence_run → settings →
# adi/numerics → flux/dissipation_coefficients, for instance. A header no other header opens with
# costs a unit; the first includes are chosen so that as few as possible are left (a maximum
# matching of headers to the headers they include: 131 headers in 56 units, 78 before and 98
# without chains). A new header should open with one of its includes that no header opens with
# yet. The include-guard check of every header is then the layer check's lint.
set(opened)  # every header that is some header's first include, as above
foreach(header IN LISTS tdflutter_headers)
  # The lines that are not blank and not // comments (comments can hold brackets and semicolons,
  # which a CMake list would misread).
  file(STRINGS ${PROJECT_SOURCE_DIR}/include/${header} lines ENCODING UTF-8 REGEX "^[ \t]*[^/ \t]")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    if(line STREQUAL "#pragma once")
      continue()
    endif()
    if(line MATCHES "^#include [<\"]([^>\"]+)[>\"]")
      set(included ${CMAKE_MATCH_1})
      if("<${included}>" IN_LIST precompiled_headers OR included STREQUAL "Eigen/Core")
        continue()
      endif()
      if(included MATCHES "^tdflutter/" AND included IN_LIST tdflutter_headers)
        string(MAKE_C_IDENTIFIER ${header} id)
        set(opens_with_${id} ${included})
        list(APPEND opened ${included})
      endif()
    endif()
    break()  # anything else ends the header's opening
  endforeach()
endforeach()
# Units for the headers nobody opens with; then, chain by chain, the headers their units open
# with are covered. A header left over (a cycle of first includes) gets a unit of its own.
set(unit_headers)
foreach(header IN LISTS tdflutter_headers)
  if(NOT header IN_LIST opened)
    list(APPEND unit_headers ${header})
  endif()
endforeach()
set(covered)
set(frontier ${unit_headers})
while(frontier)
  set(next)
  foreach(header IN LISTS frontier)
    string(MAKE_C_IDENTIFIER ${header} id)
    if(DEFINED opens_with_${id} AND NOT opens_with_${id} IN_LIST covered)
      list(APPEND covered ${opens_with_${id}})
      list(APPEND next ${opens_with_${id}})
    endif()
  endforeach()
  set(frontier ${next})
endwhile()
set(header_units)
foreach(header IN LISTS tdflutter_headers)
  if(header IN_LIST covered)
    continue()
  endif()
  string(MAKE_C_IDENTIFIER ${header} unit)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/alone/${unit}.cpp)
  file(CONFIGURE OUTPUT ${file} CONTENT "#include <${header}>\n#include <${header}>  // and twice: include guards\n")
  list(APPEND header_units ${file})
endforeach()
list(LENGTH tdflutter_headers headers_in_all)
list(LENGTH header_units units_in_all)
message(STATUS "tdflutter: ${headers_in_all} headers checked alone in ${units_in_all} units")
add_library(tdflutter_headers_alone OBJECT ${header_units})
target_link_libraries(tdflutter_headers_alone PRIVATE tdflutter::tdflutter)
if(TARGET tdflutter::case_file)
  target_link_libraries(tdflutter_headers_alone PRIVATE tdflutter::case_file)
endif()
if(TARGET tdflutter::mpi)
  target_link_libraries(tdflutter_headers_alone PRIVATE tdflutter::mpi)
endif()
target_compile_options(tdflutter_headers_alone PRIVATE -O0 -g0 -Wall -Wextra -Wpedantic)
target_compile_definitions(tdflutter_headers_alone PRIVATE TDFLUTTER_SEPARATE_COMPILATION)
# Eigen and the standard library come precompiled: parsing them was half of each unit's time.
# The check is about tdflutter's own includes; a missing standard or Eigen include would pass it.
target_precompile_headers(tdflutter_headers_alone PRIVATE ${precompiled_headers})
# The umbrella header-only, with its definitions, warnings on: the downstream test does that
# (-Wall -Wextra -Wpedantic -Werror, tests/downstream/run.cmake) where the command line is built;
# without it, this unit.
if(NOT TARGET tdflutter_cli)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/header_only.cpp CONTENT "#include <tdflutter/tdflutter.hpp>\n")
  add_library(tdflutter_header_only OBJECT ${CMAKE_CURRENT_BINARY_DIR}/header_only.cpp)
  target_link_libraries(tdflutter_header_only PRIVATE tdflutter::tdflutter)
  target_compile_options(tdflutter_header_only PRIVATE -O0 -g0 -Wall -Wextra -Wpedantic)
endif()

# Concept checks are static_asserts: this test passes by compiling, and runs to show it did.
add_executable(test_concepts test_concepts.cpp)
target_link_libraries(test_concepts PRIVATE tdflutter_instances)
tdflutter_program_unit(test_concepts)
add_test(NAME compile.concepts COMMAND test_concepts)

# A wrong type is rejected with the concept's name: each file in fail/ must not compile, and the
# compiler's message must name the concept its first line says (// expect: <regex>). The files
# are compiled together once (compile.rejects.compile: 3 s, where one at a time took 14 s), and
# each case's test reads its message from that compile's log.
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB fail_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fail/*.cpp)
set(fail_log ${CMAKE_CURRENT_BINARY_DIR}/fail/messages.txt)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fail)
add_test(NAME compile.rejects.compile
         COMMAND ${CMAKE_COMMAND} -DMODE=compile -DCOMPILER=${CMAKE_CXX_COMPILER} "-DSOURCES=${fail_cases}" -DLOG=${fail_log}
                 "-DINCLUDES=${PROJECT_SOURCE_DIR}/include;${eigen_includes}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_compile_error.cmake)
set_tests_properties(compile.rejects.compile PROPERTIES FIXTURES_SETUP rejected_types COST 10)
foreach(source IN LISTS fail_cases)
  get_filename_component(name ${source} NAME_WE)
  add_test(NAME compile.rejects_${name}
           COMMAND ${CMAKE_COMMAND} -DMODE=check -DSOURCE=${source} -DLOG=${fail_log}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_compile_error.cmake)
  set_tests_properties(compile.rejects_${name} PROPERTIES FIXTURES_REQUIRED rejected_types)
endforeach()

# No header includes one of a higher layer (core → grid, flux, structure, theory → bc, motion,
# io → adi, analysis → cascade → study → case_file).
add_test(NAME compile.layers COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/include/tdflutter
                                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)

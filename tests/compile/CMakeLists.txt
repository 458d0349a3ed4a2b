# Every public header must compile on its own: one generated translation unit per header.
file(GLOB_RECURSE tdflutter_headers RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/tdflutter/*.hpp)
set(header_units)
foreach(header IN LISTS tdflutter_headers)
  string(MAKE_C_IDENTIFIER ${header} unit)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/alone/${unit}.cpp)
  file(CONFIGURE OUTPUT ${file} CONTENT "#include <${header}>\n#include <${header}>  // and twice: include guards\n")
  list(APPEND header_units ${file})
endforeach()
add_library(tdflutter_headers_alone OBJECT ${header_units})
target_link_libraries(tdflutter_headers_alone PRIVATE tdflutter::tdflutter tdflutter_build_flags)

# Concept checks are static_asserts: this test passes by compiling, and runs to show it did.
add_executable(test_concepts test_concepts.cpp)
target_link_libraries(test_concepts PRIVATE tdflutter::tdflutter tdflutter_build_flags)
add_test(NAME compile.concepts COMMAND test_concepts)

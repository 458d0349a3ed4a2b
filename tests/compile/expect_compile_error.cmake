# Compiles SOURCE (syntax only) and passes only if that fails with a message matching the regex
# on its first line, "// expect: <regex>".
file(STRINGS ${SOURCE} first LIMIT_COUNT 1)
string(REGEX REPLACE "^// expect: " "" expect "${first}")
set(flags -std=c++20 -fsyntax-only -DTDFLUTTER_SEPARATE_COMPILATION)  # the declaration view: faster, same concepts
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags -I${dir})
endforeach()
execute_process(COMMAND ${COMPILER} ${flags} ${SOURCE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled, but a wrong type must be rejected")
endif()
if(NOT "${out}${err}" MATCHES "${expect}")
  message(FATAL_ERROR "the compiler's message does not match '${expect}':\n${err}")
endif()
message(STATUS "rejected as expected: ${expect}")

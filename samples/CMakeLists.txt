# A sample program: its unit at the programs' level (TDFLUTTER_PROGRAM_OPTIONS, top-level
# CMakeLists.txt), linked with what it uses besides the precompiled instances.
function(tdflutter_sample name)
  add_executable(${name} ${name}/main.cpp)
  target_link_libraries(${name} PRIVATE tdflutter_instances ${ARGN})
  tdflutter_program_unit(${name})
endfunction()

tdflutter_sample(wedge)

# Pictures for docs/ need OpenCV (Debian: libopencv-dev); optional.
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(OpenCV_FOUND)
  tdflutter_sample(cascade_pictures ${OpenCV_LIBS})
  target_include_directories(cascade_pictures SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
else()
  message(STATUS "tdflutter: cascade_pictures disabled (needs OpenCV: apt-get install libopencv-dev)")
endif()

if(NOT TARGET tdflutter::case_file)
  message(STATUS "tdflutter: case-file samples and the command line disabled (needs toml++: libtomlplusplus-dev)")
  return()
endif()

# Samples that read case files.
foreach(sample IN ITEMS steady_cascade forced_pitching frequency_domain convergence_study convergence_to_theory flutter)
  tdflutter_sample(${sample} tdflutter_case_file_instances)
endforeach()

# Case-file samples whose plots need the render library when it is there: bending–torsion
# flutter (p-k and the coupled time domain) and the whole row (wheel: modes from one free
# response, mistuning, the reduced-order model).
foreach(sample IN ITEMS bending_torsion wheel)
  tdflutter_sample(${sample} tdflutter_case_file_instances)
  if(TDFLUTTER_HAS_RENDER)
    target_link_libraries(${sample} PRIVATE tdflutter::render)
    target_compile_definitions(${sample} PRIVATE TDFLUTTER_HAS_RENDER)
  endif()
endforeach()

# The command line (CLI11, Debian libcli11-dev): installed with the library.
find_package(CLI11 CONFIG QUIET)
if(CLI11_FOUND)
  add_executable(tdflutter_cli tdflutter/main.cpp)
  set_target_properties(tdflutter_cli PROPERTIES OUTPUT_NAME tdflutter)
  target_link_libraries(tdflutter_cli PRIVATE tdflutter_case_file_instances CLI11::CLI11)
  tdflutter_program_unit(tdflutter_cli)
  if(TDFLUTTER_HAS_RENDER)
    # The pictures live in a module loaded when the CLI draws (render/include/tdflutter/render/
    # plugin.hpp): the CLI itself links neither OpenCV nor OSMesa, whose ~250 shared libraries
    # would cost every start ~0.2 s. The module is built next to the CLI and installed in
    # <libdir>/tdflutter, which the CLI finds relative to its own directory.
    add_library(tdflutter_render_plugin MODULE tdflutter/render_plugin.cpp)
    target_link_libraries(tdflutter_render_plugin PRIVATE tdflutter::render tdflutter_build_flags)
    set_target_properties(tdflutter_render_plugin PROPERTIES OUTPUT_NAME tdflutter_render PREFIX lib
                          CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    # The module draws the study's results and calls none of its heavy functions: in the
    # declaration view (core/config.hpp) it does not parse their bodies (its unit 16 -> 7 s). The
    # few small functions it calls are inline in both views; --no-undefined makes the link fail,
    # not the CLI's dlopen, if it ever calls one that is only declared.
    target_compile_definitions(tdflutter_render_plugin PRIVATE TDFLUTTER_SEPARATE_COMPILATION)
    target_link_options(tdflutter_render_plugin PRIVATE -Wl,--no-undefined)
    add_dependencies(tdflutter_cli tdflutter_render_plugin)
    file(RELATIVE_PATH plugin_dir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/tdflutter)
    target_include_directories(tdflutter_cli PRIVATE ${PROJECT_SOURCE_DIR}/render/include)
    target_link_libraries(tdflutter_cli PRIVATE ${CMAKE_DL_LIBS})
    target_compile_definitions(tdflutter_cli PRIVATE TDFLUTTER_HAS_RENDER TDFLUTTER_RENDER_PLUGIN_RELATIVE_DIR="${plugin_dir}")
    install(TARGETS tdflutter_render_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tdflutter)
  endif()
  # `mpirun -np P tdflutter wheel`: the row's passages over P processes (MPI_Init only in `wheel`).
  if(TARGET tdflutter::mpi)
    target_link_libraries(tdflutter_cli PRIVATE tdflutter::mpi)
    target_compile_definitions(tdflutter_cli PRIVATE TDFLUTTER_HAS_MPI)
  endif()
  install(TARGETS tdflutter_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # Sharp biconvex cascades against shock–expansion theory (docs/sections).
  tdflutter_sample(sharp_sections tdflutter_case_file_instances CLI11::CLI11)
  if(TDFLUTTER_HAS_RENDER)
    target_link_libraries(sharp_sections PRIVATE tdflutter::render)
    target_compile_definitions(sharp_sections PRIVATE TDFLUTTER_HAS_RENDER)
  endif()
else()
  message(STATUS "tdflutter: the tdflutter command line is disabled (needs CLI11: libcli11-dev)")
endif()

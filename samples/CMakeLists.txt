add_executable(wedge wedge/main.cpp)
target_link_libraries(wedge PRIVATE tdflutter::tdflutter tdflutter_build_flags)

# Samples that read case files need toml++ (Debian: libtomlplusplus-dev).
find_package(tomlplusplus 3 QUIET)
if(tomlplusplus_FOUND)
  add_executable(steady_cascade steady_cascade/main.cpp)
  target_link_libraries(steady_cascade PRIVATE tdflutter::tdflutter tdflutter_build_flags tomlplusplus::tomlplusplus)
  add_executable(forced_pitching forced_pitching/main.cpp)
  target_link_libraries(forced_pitching PRIVATE tdflutter::tdflutter tdflutter_build_flags tomlplusplus::tomlplusplus)
else()
  message(STATUS "tdflutter: case-file samples disabled (needs toml++: apt-get install libtomlplusplus-dev)")
endif()

# Pictures for docs/ need OpenCV (Debian: libopencv-dev); optional.
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(OpenCV_FOUND)
  add_executable(cascade_pictures cascade_pictures/main.cpp)
  target_link_libraries(cascade_pictures PRIVATE tdflutter::tdflutter tdflutter_build_flags ${OpenCV_LIBS})
  target_include_directories(cascade_pictures SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
else()
  message(STATUS "tdflutter: cascade_pictures disabled (needs OpenCV: apt-get install libopencv-dev)")
endif()

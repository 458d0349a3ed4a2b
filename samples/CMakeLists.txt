add_executable(wedge wedge/main.cpp)
target_link_libraries(wedge PRIVATE tdflutter::tdflutter tdflutter_build_flags)

# The renderer (OSMesa + OpenCV) arrives with the render issue; its dependencies are optional:
# the core library and everything else build without them.
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs videoio)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET osmesa)
endif()
if(NOT OpenCV_FOUND OR NOT OSMESA_FOUND)
  message(STATUS "tdflutter: renderer disabled (needs OpenCV and OSMesa: apt-get install libopencv-dev libosmesa6-dev)")
  return()
endif()
message(STATUS "tdflutter: OpenCV ${OpenCV_VERSION} and OSMesa ${OSMESA_VERSION} found; the renderer target comes with the render issue")

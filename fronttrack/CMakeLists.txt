# Front-tracking finite-difference Navier–Stokes solver (production). Not yet implemented.
file(GLOB CAPS_FT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CAPS_FT_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
if(CAPS_FT_SOURCES)
  add_library(caps_fronttrack STATIC ${CAPS_FT_SOURCES})
  target_include_directories(caps_fronttrack PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(caps_fronttrack PUBLIC caps_common PkgConfig::FFTW3 SuiteSparse::cholmod)
endif()

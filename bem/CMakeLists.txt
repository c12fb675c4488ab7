# Blake-image Stokes boundary-element solver (reference at the Stokes limit).
file(GLOB CAPS_BEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CAPS_BEM_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
if(CAPS_BEM_SOURCES)
  add_library(caps_bem STATIC ${CAPS_BEM_SOURCES})
  target_include_directories(caps_bem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(caps_bem PUBLIC caps_common PRIVATE GSL::gsl)  # singular_quadrature.cpp
  # The O(N²) kernel loops vectorise only if sqrt need not set errno (no result changes).
  target_compile_options(caps_bem PRIVATE -fno-math-errno)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(bemcapsule main.cpp)
  target_link_libraries(bemcapsule PRIVATE caps_bem)
endif()
if(TARGET caps_bem)
  # A diagnostic tool: the BEM velocity of a given shape (tools/shape_velocity_main.cpp).
  add_executable(bem_shape_velocity tools/shape_velocity_main.cpp)
  target_link_libraries(bem_shape_velocity PRIVATE caps_bem)
endif()
if(benchmark_FOUND AND TARGET caps_bem)
  add_executable(bench_single_layer bench/single_layer_bench.cpp)
  target_link_libraries(bench_single_layer PRIVATE caps_bem benchmark::benchmark)
  target_compile_options(bench_single_layer PRIVATE -fno-math-errno)  # its direct-sum baseline
endif()

# The shared membrane-mechanics library: every .cpp under common/ belongs to it, except the
# *_main.cpp entry points of the tools built below.
file(GLOB_RECURSE CAPS_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CAPS_COMMON_SOURCES EXCLUDE REGEX "_main\\.cpp$")
add_library(caps_common STATIC ${CAPS_COMMON_SOURCES})
target_include_directories(caps_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                              ${PROJECT_BINARY_DIR}/generated/caps
                                              ${HDF5_INCLUDE_DIRS})
target_link_libraries(caps_common PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
                                         tomlplusplus::tomlplusplus ${HDF5_LIBRARIES})
target_compile_definitions(caps_common PUBLIC ${HDF5_DEFINITIONS})

add_executable(caps_summary tools/caps_summary_main.cpp)
target_link_libraries(caps_summary PRIVATE caps_common)

add_executable(caps_box_correction tools/caps_box_correction_main.cpp)
target_link_libraries(caps_box_correction PRIVATE caps_common)
add_executable(caps_box_strain tools/caps_box_strain_main.cpp)
target_link_libraries(caps_box_strain PRIVATE caps_common)

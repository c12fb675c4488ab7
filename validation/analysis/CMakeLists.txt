# Validation analysis: caps_analysis (manifest, quasi-steady points, fits and the JSON sections)
# and the caps_analyze tool.
add_library(caps_analysis STATIC fit.cpp finite_size.cpp points.cpp manifest.cpp runs.cpp
            sections/run_entries.cpp sections/differences.cpp sections/fits.cpp
            sections/theory_curves.cpp)
target_include_directories(caps_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(caps_analysis PUBLIC caps_common PRIVATE GSL::gsl)  # GSL: fit.cpp, finite_size.cpp

add_executable(caps_analyze caps_analyze_main.cpp)
target_link_libraries(caps_analyze PRIVATE caps_analysis)

# One GoogleTest file per module: tests/common/test_<module>.cpp, tests/bem/..., tests/fronttrack/...
include(GoogleTest)
foreach(part common bem fronttrack validation)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/test_*.cpp)
  if(NOT _tests)
    continue()
  endif()
  set(target tests_${part})
  add_executable(${target} ${_tests})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE GTest::gtest_main caps_common)
  if(part STREQUAL "common")  # test_box_correction integrates with GSL's Gauss–Legendre tables
    target_link_libraries(${target} PRIVATE GSL::gsl)
  endif()
  if(part STREQUAL "bem" AND TARGET caps_bem)
    target_link_libraries(${target} PRIVATE caps_bem)
  endif()
  if(part STREQUAL "fronttrack" AND TARGET caps_fronttrack)
    # CHOLMOD: the reference solve of test_fft_solver.cpp.
    target_link_libraries(${target} PRIVATE caps_fronttrack SuiteSparse::cholmod)
    if(TARGET caps_bem)  # the cross-method comparison runs the boundary-element solver too
      target_link_libraries(${target} PRIVATE caps_bem)
    endif()
  endif()
  if(part STREQUAL "validation" AND TARGET caps_analysis)
    target_link_libraries(${target} PRIVATE caps_analysis)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# Command-line contract of both solvers (exit codes and one-line errors).
foreach(solver bemcapsule ftcapsule)
  if(TARGET ${solver})
    add_test(NAME Cli.${solver} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:${solver}>)
  endif()
endforeach()
# What each solver writes and prints (--version, --print-defaults, final line, full disk).
foreach(solver bemcapsule ftcapsule)
  if(TARGET ${solver})
    add_test(NAME Cli.outputs.${solver} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs.sh $<TARGET_FILE:${solver}>)
  endif()
endforeach()

# The run contract end to end (output folder, --resume, signals, exit 3 before a bad row); the
# scripts read the HDF5 files with Debian's python3 and h5py (scripts/setup.sh).
find_program(CAPS_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(CAPS_PYTHON3 AND TARGET caps_summary)
  if(TARGET ftcapsule)
    add_test(NAME Cli.ftcapsule_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/ft_run_guards.sh
             $<TARGET_FILE:ftcapsule> $<TARGET_FILE:caps_summary> ${CAPS_PYTHON3})
  endif()
  if(TARGET bemcapsule)
    add_test(NAME Cli.bemcapsule_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bem_run_guards.sh
             $<TARGET_FILE:bemcapsule> $<TARGET_FILE:caps_summary> ${CAPS_PYTHON3})
  endif()
endif()

if(TARGET caps_analyze)
  add_test(NAME Cli.caps_analyze
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/analyze_bad_input.sh $<TARGET_FILE:caps_analyze>)
endif()

# End-to-end validation: the smoke suite of the workflow validation/Snakefile (Snakemake), its
# analysis and report; which runs the workflow reruns after a change; and the smoke suite on a
# one-node Slurm cluster (label slurm: needs root, installs slurm-wlm and munge, skips when
# Slurm cannot start; not in scripts/test.sh, run by .ci/run). The report needs Debian's
# python3 with numpy, matplotlib and h5py (scripts/setup.sh).
find_program(CAPS_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(CAPS_SNAKEMAKE snakemake)
# The report's verdicts on synthetic analysis input (validation/report_sections/verdicts.py).
if(CAPS_PYTHON3)
  add_test(NAME Validation.verdicts
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/verdicts_test.py)
  add_test(NAME Validation.cross_check
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/cross_check_test.py)
  add_test(NAME Validation.acceptance
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/acceptance_test.py)
  add_test(NAME Validation.cost_model
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/test_cost_model.py)
  add_test(NAME Validation.keep_stage
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/keep_stage_test.py)
  add_test(NAME Validation.manifest
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/manifest_test.py)
  add_test(NAME Validation.membrane_roughness
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/membrane_roughness_test.py)
  add_test(NAME Validation.box_table
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/box_table_test.py)
  add_test(NAME Validation.compare_runs
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/compare_runs_test.py)
  add_test(NAME Validation.series_windows
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/series_windows_test.py)
  add_test(NAME Validation.membrane_state
           COMMAND ${CAPS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validation/membrane_state_test.py)
endif()
if(CAPS_PYTHON3 AND CAPS_SNAKEMAKE AND TARGET caps_analyze AND TARGET bemcapsule AND TARGET ftcapsule)
  add_test(NAME Validation.smoke
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/smoke_suite.sh ${CAPS_PYTHON3} ${PROJECT_BINARY_DIR} ${CAPS_SNAKEMAKE})
  set_tests_properties(Validation.smoke PROPERTIES TIMEOUT 600 PROCESSORS 2 RESOURCE_LOCK validation_suites)
  add_test(NAME Validation.workflow_rerun
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/workflow_rerun.sh ${PROJECT_BINARY_DIR} ${CAPS_SNAKEMAKE})
  set_tests_properties(Validation.workflow_rerun PROPERTIES TIMEOUT 600 PROCESSORS 2)
  add_test(NAME Validation.slurm
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/slurm_smoke.sh ${CAPS_PYTHON3} ${PROJECT_BINARY_DIR} ${CAPS_SNAKEMAKE})
  set_tests_properties(Validation.slurm PROPERTIES TIMEOUT 1200 PROCESSORS 2 LABELS slurm
                       SKIP_RETURN_CODE 77 RESOURCE_LOCK validation_suites)
endif()

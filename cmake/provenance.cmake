# Build provenance written into every output file (common/io/provenance.hpp): the git commit
# with a dirty flag (tracked files changed), the compiler and the C++ flags. Fixed at configure
# time; the configure step is re-run when HEAD, the branch or the index changes (a commit), so
# the commit is current after `cmake --build`. Edits that are not staged do not re-run it: the
# dirty flag is that of the last configure.
set(CAPS_GIT_COMMIT "unknown")
set(CAPS_GIT_DIRTY "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _rc ERROR_QUIET)
  if(_rc EQUAL 0)
    set(CAPS_GIT_COMMIT ${_commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                    OUTPUT_VARIABLE _status RESULT_VARIABLE _rc ERROR_QUIET)
    if(_rc EQUAL 0)
      if(_status STREQUAL "")
        set(CAPS_GIT_DIRTY "false")
      else()
        set(CAPS_GIT_DIRTY "true")
      endif()
    endif()
    # Re-configure when the checked-out commit changes.
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --symbolic-full-name HEAD
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                    OUTPUT_VARIABLE _ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    foreach(_what HEAD index packed-refs ${_ref})
      execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-path ${_what}
                      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                      OUTPUT_VARIABLE _path OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      if(_path AND EXISTS "${_path}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_path}")
      endif()
    endforeach()
  endif()
endif()

# The stamp of build_info.hpp.in: "CAPS-PROVENANCE[<commit, 40 wide>|<dirty flag, 7 wide>]",
# of fixed length whatever the commit, so that only its bytes differ between commits.
function(caps_pad out value width)
  string(LENGTH "${value}" _n)
  if(_n GREATER ${width})
    message(FATAL_ERROR "provenance: '${value}' is longer than ${width} characters")
  endif()
  math(EXPR _pad "${width} - ${_n}")
  string(REPEAT " " ${_pad} _spaces)
  set(${out} "${value}${_spaces}" PARENT_SCOPE)
endfunction()
caps_pad(_commit_field "${CAPS_GIT_COMMIT}" 40)
caps_pad(_dirty_field "${CAPS_GIT_DIRTY}" 7)
set(CAPS_PROVENANCE_STAMP "CAPS-PROVENANCE[${_commit_field}|${_dirty_field}]")

set(CAPS_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type)
get_directory_property(_options COMPILE_OPTIONS)
list(JOIN _options " " _options)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type}} ${_options} ${OpenMP_CXX_FLAGS}"
       CAPS_CXX_FLAGS)
set(CAPS_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/common/build_info.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/caps/build_info.hpp @ONLY)

# WSDF_GIT_COMMIT: the commit the build is configured from, for --version (daemon/version/). Pass
# -DWSDF_GIT_COMMIT=... when building from a source tarball; "unknown" when there is no git checkout.
# The moving parts of git (HEAD, the branch ref) are configure dependencies, so a commit re-runs CMake and
# --version never names a stale commit.
if(NOT DEFINED WSDF_GIT_COMMIT)
  set(WSDF_GIT_COMMIT "unknown")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE git_rc
                    OUTPUT_VARIABLE git_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(git_rc EQUAL 0 AND git_commit)
      set(WSDF_GIT_COMMIT ${git_commit})
      execute_process(COMMAND ${GIT_EXECUTABLE} diff --quiet HEAD --
                      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE git_dirty ERROR_QUIET)
      if(NOT git_dirty EQUAL 0)
        string(APPEND WSDF_GIT_COMMIT "-dirty")
      endif()
      foreach(git_file HEAD refs/heads)
        execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-path ${git_file}
                        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_path
                        OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
        if(git_file STREQUAL "refs/heads")
          execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD
                          WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_ref
                          OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
          if(NOT git_ref)
            continue()
          endif()
          execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-path ${git_ref}
                          WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_path
                          OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
        endif()
        if(git_path AND EXISTS ${git_path})
          set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${git_path})
        endif()
      endforeach()
    endif()
  endif()
endif()
message(STATUS "wsdf-slam ${PROJECT_VERSION} (git ${WSDF_GIT_COMMIT})")

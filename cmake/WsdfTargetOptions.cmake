# One place for the compiler flags every target of ours gets: strict warnings (as errors when WSDF_WERROR is
# on, as scripts/ and CI do), and the sanitizers when WSDF_SANITIZE is on. WSDF_WERROR is off for a plain
# `cmake` build so that a newer compiler's new warning never breaks a user's build.
option(WSDF_WERROR "Treat compiler warnings as errors (ON in scripts/ and CI)" OFF)

function(wsdf_target_options target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
    -Wold-style-cast -Woverloaded-virtual -Wnull-dereference)
  if(WSDF_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(WSDF_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all
                                             -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

if(WSDF_SANITIZE)
  # Libraries that our targets link statically must carry the same instrumentation.
  add_link_options(-fsanitize=address,undefined)
endif()

# Adds every immediate subdirectory of the current source directory that has a CMakeLists.txt, so that
# components (drivers/robosense, tools/offline, tests/core, ...) can be added without editing their parent.
function(wsdf_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()

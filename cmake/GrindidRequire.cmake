# grindid_require_targets(<what> <target>...): a configure error naming <what> and every missing
# target, instead of silently leaving <what> out of the build.
function(grindid_require_targets what)
  set(_missing)
  foreach(_target IN LISTS ARGN)
    if(NOT TARGET ${_target})
      list(APPEND _missing ${_target})
    endif()
  endforeach()
  if(_missing)
    list(JOIN _missing ", " _names)
    message(FATAL_ERROR "${what} needs ${_names}, which no CMakeLists.txt defined before it "
      "(a part missing from the tree, or added after its users)")
  endif()
endfunction()

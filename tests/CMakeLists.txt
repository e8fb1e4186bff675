# Each part lives in its own folder with its own CMakeLists.txt. Shared test helpers are included
# as "support/<name>.hpp" (e.g. support/scratch_dir.hpp: every test's files go into a mkdtemp folder).
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB _parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _parts)
# fuzz/ is not a test suite: the top level adds it with GRINDID_BUILD_FUZZERS.
list(REMOVE_ITEM _parts fuzz)
foreach(_part IN LISTS _parts)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_part}/CMakeLists.txt)
    add_subdirectory(${_part})
  endif()
endforeach()

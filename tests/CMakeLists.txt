# Each subfolder holds the tests of one part (radiosity/, runtime/, translator/, ...).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB test_parts LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_parts)
foreach(part ${test_parts})
  if(IS_DIRECTORY ${part} AND EXISTS ${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The repository stands alone: no tracked file may cite a path outside it, or a numbered section
# of the design that used to live outside it (the design is docs/DESIGN.md).
add_test(NAME repository_no_outside_references
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/repository/no_outside_references.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repository_no_outside_references PROPERTIES SKIP_RETURN_CODE 77)

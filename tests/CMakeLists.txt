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

# Benchmarks and studies (not tests): each part's folder has its own CMakeLists.txt.
find_package(benchmark REQUIRED)

file(GLOB bench_parts LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT bench_parts)
foreach(part ${bench_parts})
  if(IS_DIRECTORY ${part} AND EXISTS ${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

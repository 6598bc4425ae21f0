cmake_minimum_required(VERSION 3.25)
# C is enabled too: LLVM's FindFFI (pulled in by find_package(Clang)) needs it.
project(mssp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra)

option(MSSP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MSSP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()

# Install destinations (bin, lib, include, share): cmake/MsspPackage.cmake. The solver looks
# for its built-in scenes in MSSP_INSTALL_SCENESDIR, relative to its own folder.
include(GNUInstallDirs)
set(MSSP_INSTALL_SCENESDIR ${CMAKE_INSTALL_DATADIR}/mssp/scenes)
file(RELATIVE_PATH MSSP_SCENES_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${MSSP_INSTALL_SCENESDIR})

# Every part is a folder with its own CMakeLists.txt; the order is the dependency order
# (the runtime before the translator that emits calls to it, both before what they build).
foreach(part runtime translator radiosity_src generated examples bench sim tests)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
include(cmake/MsspPackage.cmake)

# cmake --install: msspc, libmssp and its headers, the CMake package `mssp` (targets
# mssp::mssp, mssp::progress and mssp::msspc, function mssp_add_program; find_package(mssp 0.1 CONFIG)), and
# the radiosity programs with their built-in scenes (found at BIN/../share/mssp/scenes).
include(CMakePackageConfigHelpers)
set(MSSP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mssp CACHE STRING "Where the mssp CMake package is installed")

install(TARGETS mssp mssp_progress msspc EXPORT msspTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/mssp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT msspTargets NAMESPACE mssp:: DESTINATION ${MSSP_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/msspConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/msspConfig.cmake INSTALL_DESTINATION ${MSSP_INSTALL_CMAKEDIR})
# 0.x: a request for 0.1 takes any 0.1.z, not 0.2.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/msspConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/msspConfig.cmake ${PROJECT_BINARY_DIR}/msspConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/translator/cmake/MsspAddProgram.cmake
        DESTINATION ${MSSP_INSTALL_CMAKEDIR})

if(TARGET multipath)
  install(TARGETS multipath multipath_master multipath_slave multipath_cluster RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  file(GLOB scene_files ${PROJECT_SOURCE_DIR}/scenes/*.obj ${PROJECT_SOURCE_DIR}/scenes/*.mtl)
  install(FILES ${scene_files} DESTINATION ${MSSP_INSTALL_SCENESDIR})
endif()

# Clang 14's CMake package, for msspc and for the fuzz target of its pragma front end
# (tests/fuzz). llvm-config (llvm-config-14 first) says where LLVM's is; elsewhere, set
# MSSPC_LLVM_CONFIG, or LLVM_DIR and Clang_DIR, or CMAKE_PREFIX_PATH. Defines the imported
# targets clang-cpp and LLVM in the including directory.
find_program(MSSPC_LLVM_CONFIG NAMES llvm-config-14 llvm-config DOC "llvm-config of the LLVM msspc is built on")
if(MSSPC_LLVM_CONFIG)
  execute_process(COMMAND ${MSSPC_LLVM_CONFIG} --cmakedir OUTPUT_VARIABLE llvm_cmake_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
find_package(LLVM 14 REQUIRED CONFIG HINTS ${llvm_cmake_dir})
find_package(Clang REQUIRED CONFIG HINTS ${LLVM_DIR}/../clang)

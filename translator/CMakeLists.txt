# msspc: the library that does the work (msspc_lib) and the thin command-line tool.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/ClangLibraries.cmake)
# FileCheck, for the translator's tests.
set(MSSPC_LLVM_TOOLS_DIR "${LLVM_TOOLS_BINARY_DIR}" CACHE INTERNAL "LLVM's tools")

set(MSSPC_CLANG_RESOURCE_DIR "${LLVM_LIBRARY_DIR}/clang/${LLVM_PACKAGE_VERSION}")

add_library(msspc_lib STATIC
  lib/PragmaHandler.cpp
  lib/Attachment.cpp
  lib/ProgramContext.cpp
  lib/StateAnalysis.cpp
  lib/BlockAccess.cpp
  lib/FieldSwap.cpp
  lib/HiddenState.cpp
  lib/HiddenStateFunctions.cpp
  lib/ProgramLowering.cpp
  lib/SourceEdits.cpp
  lib/TranslateAction.cpp
  lib/Emitter.cpp
  lib/MappedText.cpp
  lib/BlockDump.cpp
  lib/DependencyFile.cpp
  lib/OutputFiles.cpp)
# The runtime's vocabulary.h: the words (block kinds, predictors, shapes) both sides share.
target_include_directories(msspc_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/runtime/include)
target_include_directories(msspc_lib SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})
target_compile_definitions(msspc_lib PRIVATE MSSPC_CLANG_RESOURCE_DIR="${MSSPC_CLANG_RESOURCE_DIR}")
# Debian builds LLVM without exceptions but with RTTI; match it in the Clang-facing code.
target_compile_options(msspc_lib PRIVATE -fno-exceptions)
target_link_libraries(msspc_lib PUBLIC clang-cpp LLVM)

add_executable(msspc tool/msspc.cpp)
target_include_directories(msspc SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})  # llvm::cl
target_link_libraries(msspc PRIVATE msspc_lib)

# In the source tree, mssp_add_program uses these; an installed tree defines them in
# msspConfig.cmake (the package: cmake/MsspPackage.cmake).
add_executable(mssp::msspc ALIAS msspc)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/MsspAddProgram.cmake)

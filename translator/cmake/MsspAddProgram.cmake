# mssp_add_program(NAME SOURCE [SOURCES more.cpp ...] [LINK_LIBRARIES lib ...]
#                  [INCLUDE_DIRECTORIES dir ...] [COMPILE_DEFINITIONS DEF ...])
#
# Translates SOURCE (annotated with #pragma mssp) with msspc at build time and builds
#   NAME_master  mpirun -np 1 NAME_master ARGS : -np K NAME_slave
#   NAME_slave
#   NAME         the combined program, rank 0 the master: mpirun -np K+1 NAME ARGS
# SOURCES are the program's other files, compiled once into all three (a main among them
# is renamed mssp_user_main; the generated master's main starts the runtime, then calls it). LINK_LIBRARIES,
# INCLUDE_DIRECTORIES and COMPILE_DEFINITIONS apply to all three and to msspc's parse.
# Needs the targets mssp::msspc (the translator) and mssp::mssp (the runtime): in the
# mssp source tree they exist; elsewhere find_package(mssp) defines them.
function(mssp_add_program name source)
  cmake_parse_arguments(PARSE_ARGV 2 program "" "" "SOURCES;LINK_LIBRARIES;INCLUDE_DIRECTORIES;COMPILE_DEFINITIONS")
  if(program_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "mssp_add_program(${name}): unknown arguments ${program_UNPARSED_ARGUMENTS}")
  endif()
  get_filename_component(source_path ${source} ABSOLUTE)
  get_filename_component(source_dir ${source_path} DIRECTORY)
  get_filename_component(stem ${source_path} NAME_WE)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${name}_msspc)
  set(master ${out_dir}/${stem}_master.cpp)
  set(slave ${out_dir}/${stem}_slave.cpp)

  # msspc parses SOURCE with the flags the master is compiled with.
  set(includes "$<TARGET_PROPERTY:${name}_master,INCLUDE_DIRECTORIES>")
  set(defines "$<TARGET_PROPERTY:${name}_master,COMPILE_DEFINITIONS>")
  add_custom_command(
    OUTPUT ${master} ${slave}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND mssp::msspc ${source_path} -o ${out_dir} --root ${CMAKE_SOURCE_DIR} --
            -std=c++17 "$<$<BOOL:${includes}>:-I$<JOIN:${includes},;-I>>"
            "$<$<BOOL:${defines}>:-D$<JOIN:${defines},;-D>>"
    DEPENDS ${source_path} mssp::msspc
    IMPLICIT_DEPENDS CXX ${source_path}
    COMMENT "msspc: translating ${source} into ${name}_master and ${name}_slave"
    COMMAND_EXPAND_LISTS
    VERBATIM)

  set(targets ${name}_master ${name}_slave ${name})
  if(program_SOURCES)
    # The other files, compiled once for all three programs. A main among them becomes
    # mssp_user_main, which the generated master's main calls after starting the runtime.
    add_library(${name}_sources OBJECT ${program_SOURCES})
    target_compile_definitions(${name}_sources PRIVATE main=mssp_user_main)
    list(APPEND targets ${name}_sources)
  endif()
  foreach(target ${targets})
    if(target STREQUAL "${name}_slave")
      add_executable(${target} ${slave})
    elseif(NOT target STREQUAL "${name}_sources")
      add_executable(${target} ${master})
    endif()
    target_include_directories(${target} PRIVATE ${source_dir} ${program_INCLUDE_DIRECTORIES})
    target_compile_definitions(${target} PRIVATE ${program_COMPILE_DEFINITIONS})
    target_link_libraries(${target} PRIVATE mssp::mssp ${program_LINK_LIBRARIES})
    if(program_SOURCES AND NOT target STREQUAL "${name}_sources")
      target_link_libraries(${target} PRIVATE ${name}_sources)
    endif()
    # The program's own headers may still hold #pragma mssp lines (pure declarations).
    target_compile_options(${target} PRIVATE -Wno-unknown-pragmas)
  endforeach()
  target_compile_definitions(${name} PRIVATE MSSP_COMBINED)
endfunction()

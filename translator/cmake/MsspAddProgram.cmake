# mssp_add_program(NAME SOURCE [SOURCES more.cpp ...] [LINK_LIBRARIES lib ...]
#                  [INCLUDE_DIRECTORIES dir ...] [COMPILE_DEFINITIONS DEF ...])
#
# Translates SOURCE (annotated with #pragma mssp) with msspc at build time and builds
#   NAME_master  mpirun -np 1 NAME_master ARGS : -np K NAME_slave
#   NAME_slave
#   NAME         the combined program, rank 0 the master: mpirun -np K+1 NAME ARGS
# SOURCES are the program's other files, compiled into all three. LINK_LIBRARIES,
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

  foreach(target ${name}_master ${name}_slave ${name})
    if(target STREQUAL "${name}_slave")
      add_executable(${target} ${slave} ${program_SOURCES})
    else()
      add_executable(${target} ${master} ${program_SOURCES})
    endif()
    target_include_directories(${target} PRIVATE ${source_dir} ${program_INCLUDE_DIRECTORIES})
    target_compile_definitions(${target} PRIVATE ${program_COMPILE_DEFINITIONS})
    target_link_libraries(${target} PRIVATE mssp::mssp ${program_LINK_LIBRARIES})
    # The program's own headers may still hold #pragma mssp lines (pure declarations).
    target_compile_options(${target} PRIVATE -Wno-unknown-pragmas)
  endforeach()
  target_compile_definitions(${name} PRIVATE MSSP_COMBINED)
endfunction()

# mssp_add_program(NAME SOURCE [SOURCES more.cpp ...] [MASTER_SOURCES main.cpp ...]
#                  [LINK_LIBRARIES lib ...] [INCLUDE_DIRECTORIES dir ...] [COMPILE_DEFINITIONS DEF ...]
#                  [COMBINED name] [TRANSLATED dir])
#
# Translates SOURCE (annotated with #pragma mssp) with msspc at build time and builds
#   NAME_master  mpirun -np 1 NAME_master ARGS : -np K NAME_slave
#   NAME_slave
#   NAME         the combined program, rank 0 the master: mpirun -np K+1 NAME ARGS
#                (COMBINED names it otherwise)
# With `mpirun --mca orte_enable_recovery 1 --mca orte_abort_on_non_zero_status 0 ...` a lost
# slave costs time, not the run (runtime/README.md, "Faults").
# SOURCES are the program's other files, compiled once into all three; MASTER_SOURCES only
# into the master and the combined program (a main, output code). A main among them is renamed
# mssp_user_main; the generated master's main starts the runtime, then calls it. LINK_LIBRARIES,
# INCLUDE_DIRECTORIES and COMPILE_DEFINITIONS apply to all three and to msspc's parse.
# TRANSLATED compiles the translation kept in dir (dir/STEM_master.cpp, dir/STEM_slave.cpp and
# the dir/STEM_tables.h both include) instead of running msspc (the repository's generated/, which a test keeps current).
# msspc runs again when SOURCE or a header it includes changes: it writes a dependency file,
# read through DEPFILE (Ninja; Makefiles from CMake 3.20), else IMPLICIT_DEPENDS.
# Needs the targets mssp::msspc (the translator) and mssp::mssp (the runtime): in the
# mssp source tree they exist; elsewhere find_package(mssp) defines them.
function(mssp_add_program name source)
  cmake_parse_arguments(PARSE_ARGV 2 program "" "COMBINED;TRANSLATED"
                        "SOURCES;MASTER_SOURCES;LINK_LIBRARIES;INCLUDE_DIRECTORIES;COMPILE_DEFINITIONS")
  if(program_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "mssp_add_program(${name}): unknown arguments ${program_UNPARSED_ARGUMENTS}")
  endif()
  get_filename_component(source_path ${source} ABSOLUTE)
  get_filename_component(source_dir ${source_path} DIRECTORY)
  get_filename_component(stem ${source_path} NAME_WE)
  if(program_TRANSLATED)
    set(master ${program_TRANSLATED}/${stem}_master.cpp)
    set(slave ${program_TRANSLATED}/${stem}_slave.cpp)
  else()
    _mssp_translate(${name} ${source_path} ${stem})
  endif()

  set(combined ${name})
  if(program_COMBINED)
    set(combined ${program_COMBINED})
  endif()
  add_executable(${name}_master ${master})
  add_executable(${name}_slave ${slave})
  add_executable(${combined} ${master})
  set(targets ${name}_master ${name}_slave ${combined})
  # The other files, compiled once for the programs that take them. A main among them becomes
  # mssp_user_main, which the generated master's main calls after starting the runtime.
  foreach(kind sources master_sources)
    string(TOUPPER ${kind} option)
    if(program_${option})
      add_library(${name}_${kind} OBJECT ${program_${option}})
      target_compile_definitions(${name}_${kind} PRIVATE main=mssp_user_main)
      list(APPEND targets ${name}_${kind})
    endif()
  endforeach()
  foreach(target ${targets})
    target_include_directories(${target} PRIVATE ${source_dir} ${program_INCLUDE_DIRECTORIES})
    target_compile_definitions(${target} PRIVATE ${program_COMPILE_DEFINITIONS})
    target_link_libraries(${target} PRIVATE mssp::mssp ${program_LINK_LIBRARIES})
    if(program_SOURCES AND NOT target MATCHES "_sources$")
      target_link_libraries(${target} PRIVATE ${name}_sources)
    endif()
    if(program_MASTER_SOURCES AND NOT target MATCHES "_sources$|^${name}_slave$")
      target_link_libraries(${target} PRIVATE ${name}_master_sources)
    endif()
    # The program's own headers may still hold #pragma mssp lines (pure declarations).
    target_compile_options(${target} PRIVATE -Wno-unknown-pragmas)
  endforeach()
  target_compile_definitions(${combined} PRIVATE MSSP_COMBINED)
endfunction()

# The build-time translation of mssp_add_program: sets master and slave in the caller.
function(_mssp_translate name source_path stem)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${name}_msspc)
  set(master ${out_dir}/${stem}_master.cpp)
  set(slave ${out_dir}/${stem}_slave.cpp)
  set(tables ${out_dir}/${stem}_tables.h)  # included by both
  set(depfile ${out_dir}/${stem}.d)
  # DEPFILE and IMPLICIT_DEPENDS exclude each other; Makefiles read a DEPFILE from CMake 3.20,
  # other generators from 3.21 (Ninja always).
  if(CMAKE_GENERATOR MATCHES "Ninja" OR NOT CMAKE_VERSION VERSION_LESS 3.21
     OR (CMAKE_GENERATOR MATCHES "Makefiles" AND NOT CMAKE_VERSION VERSION_LESS 3.20))
    set(header_dependencies DEPFILE ${depfile})
  else()
    set(header_dependencies IMPLICIT_DEPENDS CXX ${source_path})
  endif()

  # msspc parses SOURCE with the flags the master is compiled with.
  set(includes "$<TARGET_PROPERTY:${name}_master,INCLUDE_DIRECTORIES>")
  set(defines "$<TARGET_PROPERTY:${name}_master,COMPILE_DEFINITIONS>")
  add_custom_command(
    OUTPUT ${master} ${slave} ${tables}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND mssp::msspc ${source_path} -o ${out_dir} --root ${CMAKE_SOURCE_DIR} --dependency-file ${depfile} --
            -std=c++17 "$<$<BOOL:${includes}>:-I$<JOIN:${includes},;-I>>"
            "$<$<BOOL:${defines}>:-D$<JOIN:${defines},;-D>>"
    DEPENDS ${source_path} mssp::msspc
    ${header_dependencies}
    COMMENT "msspc: translating ${source_path} into ${name}_master and ${name}_slave"
    COMMAND_EXPAND_LISTS
    VERBATIM)
  set(master ${master} PARENT_SCOPE)
  set(slave ${slave} PARENT_SCOPE)
endfunction()

# Build-time shader compilation (Source: the shadercompile step of the SDK's build).
#
#   p9_compile_shaders(TARGET name SOURCES a_ps30.glsl b_vs30.glsl ...
#                      [PROFILE ps_3_0] [OUTPUT_DIR dir]
#                      [INCLUDE_DIRS dir ...] [DEPENDS file ...])
#
# Compiles every non-skipped combo of each source with p9-shadercompile into
#   <OUTPUT_DIR>/<stem>.p9ca          the combo archive (p9::ComboArchive::ReadFile)
#   <OUTPUT_DIR>/include/<stem>.inc   <stem>_Static_Index / <stem>_Dynamic_Index
# OUTPUT_DIR defaults to ${CMAKE_BINARY_DIR}/shaders/<name>; nothing generated lands in the source
# tree. One custom command per shader, so Ninja rebuilds only changed shaders and runs them in
# parallel; a combo that breaks its profile fails the build with compiler-style diagnostics.
# Creates the ALL target <name> (property P9_SHADER_DIR = OUTPUT_DIR) and the INTERFACE library
# <name>_headers, whose include path holds the .inc files and which depends on <name>.
# The profile comes from PROFILE, else each shader's `// PROFILE:` line or _ps30-style suffix.
# INCLUDE_DIRS are passed as -I (searched by `#include`, after the including file's folder);
# DEPENDS lists files the shaders include, so editing one recompiles them. When DEPENDS is not
# given, every *.inc / *.glsl file under the INCLUDE_DIRS is a dependency (CONFIGURE_DEPENDS glob).
set(P9_SHADERCOMPILE_JOBS 0 CACHE STRING "Threads per p9-shadercompile run (0 = all cores)")
# The sanitizer build compiles its combos with the plain build's compiler (scripts/test): the
# archives are the same bytes, and under ASan at -O0 the validator made the combo step 7 times
# slower (128 s against 18 s on 2 cores). Empty: this build's own p9-shadercompile.
set(P9_SHADERCOMPILE_TOOL "" CACHE FILEPATH "An already built p9-shadercompile to compile the shader combos with")

function(p9_compile_shaders)
  cmake_parse_arguments(ARG "" "TARGET;PROFILE;OUTPUT_DIR" "SOURCES;INCLUDE_DIRS;DEPENDS" ${ARGN})
  if(NOT ARG_TARGET OR NOT ARG_SOURCES)
    message(FATAL_ERROR "p9_compile_shaders: TARGET and SOURCES are required")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_BINARY_DIR}/shaders/${ARG_TARGET})
  endif()
  set(profile_args)
  if(ARG_PROFILE)
    set(profile_args --profile ${ARG_PROFILE})
  endif()
  set(include_args)
  set(include_depends ${ARG_DEPENDS})
  foreach(dir ${ARG_INCLUDE_DIRS})
    get_filename_component(dir ${dir} ABSOLUTE)
    list(APPEND include_args -I ${dir})
    if(NOT ARG_DEPENDS)
      file(GLOB_RECURSE found CONFIGURE_DEPENDS ${dir}/*.inc ${dir}/*.glsl)
      list(APPEND include_depends ${found})
    endif()
  endforeach()
  set(tool p9-shadercompile)
  if(P9_SHADERCOMPILE_TOOL)
    set(tool ${P9_SHADERCOMPILE_TOOL})
  endif()
  set(outputs)
  foreach(source ${ARG_SOURCES})
    get_filename_component(path ${source} ABSOLUTE)
    get_filename_component(stem ${source} NAME_WE)
    set(archive ${ARG_OUTPUT_DIR}/${stem}.p9ca)
    set(header ${ARG_OUTPUT_DIR}/include/${stem}.inc)
    add_custom_command(
      OUTPUT ${archive} ${header}
      COMMAND ${tool} ${path} -o ${ARG_OUTPUT_DIR} --header-dir ${ARG_OUTPUT_DIR}/include
              -j ${P9_SHADERCOMPILE_JOBS} ${profile_args} ${include_args}
      DEPENDS ${path} ${include_depends} ${tool}
      COMMENT "Compiling shader combos of ${stem}"
      VERBATIM)
    list(APPEND outputs ${archive} ${header})
  endforeach()
  add_custom_target(${ARG_TARGET} ALL DEPENDS ${outputs})
  set_target_properties(${ARG_TARGET} PROPERTIES P9_SHADER_DIR ${ARG_OUTPUT_DIR})
  add_library(${ARG_TARGET}_headers INTERFACE)
  target_include_directories(${ARG_TARGET}_headers INTERFACE ${ARG_OUTPUT_DIR}/include)
  add_dependencies(${ARG_TARGET}_headers ${ARG_TARGET})
endfunction()

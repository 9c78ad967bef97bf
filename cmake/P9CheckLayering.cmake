# The header-layering check, run as a test: `cmake -DP9_ROOT=<tree> -P P9CheckLayering.cmake`.
# Every library sits at a level (docs/architecture.md, "Dependency direction"); a file of a library
# may include headers of its own library and of libraries at lower levels only. An include of a
# library at the same or a higher level is an error naming the file, the line and the library,
# and the check fails (exit 1). Names that are no library (glm/, OpenImageIO/, GLSL `common/`)
# are not judged.
if(NOT P9_ROOT)
  message(FATAL_ERROR "p9 layering: set P9_ROOT to the source tree")
endif()
# library folder, level (a library's dependencies all sit at lower levels)
set(P9_LEVELS
  tier1 0  mathlib 0
  filesystem 1  bspfile 1  vmf 1  texturepack 1  bitmap 1
  shaderapi 2  studio 2
  shadercompile 3
  materialsystem 4  testscene 4
  stdshaders 5
  vbsp 6
  engine 7  stability 7
  reference 8
  tools 9)
list(LENGTH P9_LEVELS n)
set(names "")
set(i 0)
while(i LESS n)
  list(GET P9_LEVELS ${i} name)
  math(EXPR j "${i} + 1")
  list(GET P9_LEVELS ${j} level)
  set(level_${name} ${level})
  list(APPEND names ${name})
  math(EXPR i "${i} + 2")
endwhile()

set(violations "")
foreach(lib IN LISTS names)
  # shaderapi/testscene is a library of its own (test support above shadercompile).
  set(folder "${P9_ROOT}/${lib}")
  if(lib STREQUAL "testscene")
    set(folder "${P9_ROOT}/shaderapi/testscene")
  endif()
  if(NOT IS_DIRECTORY "${folder}")
    continue()
  endif()
  file(GLOB_RECURSE files "${folder}/*.h" "${folder}/*.cpp" "${folder}/*.inc")
  foreach(f IN LISTS files)
    if(lib STREQUAL "shaderapi" AND f MATCHES "/shaderapi/testscene/")
      continue()
    endif()
    # One list element per line (semicolons and brackets would split or join CMake list elements).
    file(READ "${f}" text)
    string(REPLACE ";" "_" text "${text}")
    string(REPLACE "[" "_" text "${text}")
    string(REPLACE "]" "_" text "${text}")
    string(REPLACE "\n" ";" lines "${text}")
    set(line_no 0)
    foreach(line IN LISTS lines)
      math(EXPR line_no "${line_no} + 1")
      if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([a-z0-9_]+)/")
        continue()
      endif()
      set(used "${CMAKE_MATCH_1}")
      if(used STREQUAL lib OR NOT DEFINED level_${used})
        continue()
      endif()
      if(NOT level_${used} LESS level_${lib})
        file(RELATIVE_PATH rel "${P9_ROOT}" "${f}")
        string(APPEND violations "  ${rel}:${line_no}: ${lib} (level ${level_${lib}}) includes a header of ${used} (level ${level_${used}})\n")
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "p9 layering: a library includes a header of a library at its level or above it:\n${violations}")
endif()
message("p9 layering: every include goes down the levels")

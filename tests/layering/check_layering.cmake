# The include rule of the source tree: a folder includes only the folders before it in this list
# (each backend sees base/, genome/, engine/topology/ and engine/model/ alone). Run by ctest as
#   cmake -DSOURCE_DIR=<repo> -P tests/layering/check_layering.cmake
set(order base genome engine/topology engine/model engine/body engine/config engine/evaluation
  engine/evolution engine/view engine/studies plugins engine/cli)
set(backend_sees base genome engine/topology engine/model)

# The folder of a path in `order` (or a backend), or "" for none.
function(folder_of path out)
  set(found "")
  foreach(f IN LISTS order ITEMS physics_native physics_box2d)
    string(LENGTH "${f}/" n)
    string(SUBSTRING "${path}" 0 ${n} head)
    if(head STREQUAL "${f}/")
      set(found ${f})
    endif()
  endforeach()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

function(allowed folder out)
  if(folder STREQUAL "physics_native" OR folder STREQUAL "physics_box2d")
    set(${out} ${backend_sees} ${folder} PARENT_SCOPE)
    return()
  endif()
  list(FIND order ${folder} i)
  list(SUBLIST order 0 ${i} before)
  # The CLI sits above the backends too; plugins/ builds them into its table.
  if(folder STREQUAL "plugins" OR folder STREQUAL "engine/cli")
    list(APPEND before physics_native physics_box2d)
  endif()
  set(${out} ${before} ${folder} PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE sources RELATIVE ${SOURCE_DIR}
  ${SOURCE_DIR}/base/*.h ${SOURCE_DIR}/base/*.cc ${SOURCE_DIR}/genome/*.h ${SOURCE_DIR}/genome/*.cc
  ${SOURCE_DIR}/engine/*.h ${SOURCE_DIR}/engine/*.cc ${SOURCE_DIR}/plugins/*.h
  ${SOURCE_DIR}/plugins/*.cc ${SOURCE_DIR}/physics_native/*.h ${SOURCE_DIR}/physics_native/*.cc
  ${SOURCE_DIR}/physics_box2d/*.h ${SOURCE_DIR}/physics_box2d/*.cc)
set(violations 0)
set(files 0)
foreach(src IN LISTS sources)
  folder_of(${src} folder)
  if(folder STREQUAL "")
    message(SEND_ERROR "${src}: in no folder of the include rule")
    math(EXPR violations "${violations} + 1")
    continue()
  endif()
  math(EXPR files "${files} + 1")
  allowed(${folder} ok)
  file(STRINGS ${SOURCE_DIR}/${src} lines REGEX "^#include \"")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
    folder_of(${header} to)
    if(to STREQUAL "")
      continue()
    endif()
    list(FIND ok ${to} k)
    if(k EQUAL -1)
      message(SEND_ERROR "${src} includes ${header}: ${to}/ is not below ${folder}/")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
endforeach()
if(files LESS 100)
  message(FATAL_ERROR "only ${files} source files found under ${SOURCE_DIR}")
endif()
message(STATUS "${files} files, ${violations} includes against the rule")

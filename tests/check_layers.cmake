# The layers of src/ (CMakeLists.txt, CPGWALK_LAYER_*): every #include "dir/..." of a file in
# src/<own>/ names its own folder or one before it in the order util, the model's folders, the
# analysis', the app's (each list in its order), then cli and python (the program, the Python
# module). A folder never includes one after it: no upward include, and no two folders that
# include each other. Run by the ctest style.layers:
#   cmake -DSOURCE_DIR=<repo> -DMODEL="a;b" -DANALYSIS="..." -DAPP="..." -P check_layers.cmake
# Ranks: util and the generated cpgwalk/ headers 0, then 1, 2, ... in the lists' order; cli and
# python above them all.
cmake_policy(SET CMP0057 NEW)
set(order ${MODEL} ${ANALYSIS} ${APP})
list(LENGTH order top)
math(EXPR top "${top} + 1")
function(layer_rank dir out)
  list(FIND order ${dir} i)
  if(dir STREQUAL "util" OR dir STREQUAL "cpgwalk")
    set(r 0)
  elseif(NOT i EQUAL -1)
    math(EXPR r "${i} + 1")
  elseif(dir STREQUAL "cli" OR dir STREQUAL "python")
    set(r ${top})
  else()
    set(r -1)
  endif()
  set(${out} ${r} PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE files ${SOURCE_DIR}/src/*.cpp ${SOURCE_DIR}/src/*.hpp)
set(bad 0)
set(checked 0)
foreach(f ${files})
  file(RELATIVE_PATH rel ${SOURCE_DIR}/src ${f})
  string(REGEX MATCH "^[^/]+" own ${rel})
  layer_rank(${own} own_rank)
  file(STRINGS ${f} lines REGEX "^#include \"[^\"]+/")
  foreach(line ${lines})
    string(REGEX REPLACE "^#include \"([^\"/]+)/.*" "\\1" dir "${line}")
    layer_rank(${dir} dir_rank)
    math(EXPR checked "${checked} + 1")
    if(dir_rank LESS 0)
      message(SEND_ERROR "src/${rel}: ${line}: folder '${dir}' is in no layer")
      set(bad 1)
    elseif(NOT dir STREQUAL own AND NOT dir_rank LESS own_rank)
      message(SEND_ERROR "src/${rel}: ${line}: '${dir}' comes after '${own}' (or beside it) in "
                         "the layers' order ('${own}' may include its own folder and those "
                         "before it only: CPGWALK_LAYER_* in CMakeLists.txt)")
      set(bad 1)
    endif()
  endforeach()
endforeach()
if(checked LESS 100)
  message(FATAL_ERROR "only ${checked} includes found under ${SOURCE_DIR}/src: the check read nothing")
endif()
if(bad)
  message(FATAL_ERROR "layer violations (see above)")
endif()
message(STATUS "${checked} includes checked: every one of its own folder or one before it")

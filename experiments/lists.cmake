# The lists the build takes from the programs themselves, run once they are built:
#
#   cmake -DPAPER_FIGURES=<paper_figures> -DANALYSIS_MAPS=<analysis_maps>
#         -DMAKE_OUT=<lists.mk> -DCTEST_OUT=<lists.cmake> -P lists.cmake
#
# `paper_figures --list` prints one figure per line: its id, its output file and, when it is drawn
# from the main walk, "walk"; `analysis_maps --list` one map name per line. MAKE_OUT receives
# them for the Makefile (PAPER_FIGURE_IDS, PAPER_FIGURE_OUTPUT.<id>, PAPER_FIGURE_WALK,
# ANALYSIS_MAPS), CTEST_OUT for the per-figure and per-map ctests (CPGWALK_PAPER_FIGURE_IDS,
# CPGWALK_ANALYSIS_MAPS).

cmake_minimum_required(VERSION 3.18)

# the lines `program --list` prints, as a list
function(read_list program out_var)
  execute_process(COMMAND ${program} --list RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(STRIP "${err}" err)
    message(FATAL_ERROR "${program} --list failed (exit status ${rc}): ${err}")
  endif()
  string(REGEX REPLACE "\n$" "" out "${out}")
  if(out STREQUAL "")
    message(FATAL_ERROR "${program} --list printed nothing")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  set(${out_var} "${lines}" PARENT_SCOPE)
endfunction()

# a name as make and ctest take it (no blanks, colons, % or $)
function(check_name program name)
  if(NOT name MATCHES "^[A-Za-z0-9_./+-]+$")
    message(FATAL_ERROR "${program} --list: '${name}' is not a name make and ctest can take")
  endif()
endfunction()

read_list(${PAPER_FIGURES} figure_lines)
set(ids "")
set(walk_ids "")
set(outputs "")
foreach(line IN LISTS figure_lines)
  string(REPLACE " " ";" words "${line}")
  list(LENGTH words n)
  list(GET words 0 id)
  if(n EQUAL 3)
    list(GET words 2 walk)
  endif()
  if(NOT (n EQUAL 2 OR (n EQUAL 3 AND walk STREQUAL "walk")))
    message(FATAL_ERROR "${PAPER_FIGURES} --list: '${line}' is not 'ID FILE' or 'ID FILE walk'")
  endif()
  list(GET words 1 file)
  check_name(${PAPER_FIGURES} "${id}")
  check_name(${PAPER_FIGURES} "${file}")
  list(APPEND ids ${id})
  string(APPEND outputs "PAPER_FIGURE_OUTPUT.${id} := ${file}\n")
  if(n EQUAL 3)
    list(APPEND walk_ids ${id})
  endif()
endforeach()

read_list(${ANALYSIS_MAPS} maps)
foreach(map IN LISTS maps)
  check_name(${ANALYSIS_MAPS} "${map}")
endforeach()

string(REPLACE ";" " " ids_words "${ids}")
string(REPLACE ";" " " walk_words "${walk_ids}")
string(REPLACE ";" " " map_words "${maps}")
file(WRITE ${MAKE_OUT}
     "# made by the build from `paper_figures --list` and `analysis_maps --list`\n"
     "# (experiments/lists.cmake); the Makefile includes it\n"
     "PAPER_FIGURE_IDS := ${ids_words}\n${outputs}"
     "PAPER_FIGURE_WALK := ${walk_words}\n"
     "ANALYSIS_MAPS := ${map_words}\n")
file(WRITE ${CTEST_OUT}
     "# made by the build from `paper_figures --list` and `analysis_maps --list`\n"
     "# (experiments/lists.cmake); the per-figure and per-map ctests read it\n"
     "set(CPGWALK_PAPER_FIGURE_IDS ${ids_words})\n"
     "set(CPGWALK_ANALYSIS_MAPS ${map_words})\n")

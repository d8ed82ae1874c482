# Catch2 v2 tests, one executable per concept, each test case registered with ctest
include(Catch)
add_library(cpgwalk_catch_main STATIC catch_main.cpp)
target_link_libraries(cpgwalk_catch_main PUBLIC Catch2::Catch2)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# the courseware's pages, tested in a headless Chromium: the view's and the lab's tests only
# where the machine has Chromium (and the lab's where the build has the lab: the top-level
# configure says when it has not); the core's tests need neither (make deps installs both)
find_program(CPGWALK_CHROMIUM chromium)
if(NOT CPGWALK_EMXX OR NOT CPGWALK_CHROMIUM)
  list(FILTER TEST_SOURCES EXCLUDE REGEX "/test_lab\\.cpp$")
endif()
if(NOT CPGWALK_CHROMIUM)
  list(FILTER TEST_SOURCES EXCLUDE REGEX "/test_view\\.cpp$")
  message(STATUS "the pages' tests (test_view, test_lab): skipped, chromium not found "
                 "(Debian's chromium; make deps installs it)")
endif()
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cpgwalk_core cpgwalk_catch_main)
  target_compile_definitions(${name} PRIVATE
    CPGWALK_BINARY="$<TARGET_FILE:cpgwalk>"
    CPGWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CPGWALK_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp")
  add_dependencies(${name} cpgwalk)
  # --warn NoTests: a test name that matches no test case (a ";" in a name splits it) fails
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests)
  # the label "slow" on its test cases tagged [slow] (slow_labels.cmake)
  set(slow_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_slow_labels.cmake)
  add_custom_command(TARGET ${name} POST_BUILD
    BYPRODUCTS ${slow_file}
    COMMAND ${CMAKE_COMMAND} -D TEST_EXECUTABLE=$<TARGET_FILE:${name}> -D "TEST_PREFIX=${name}: "
            -D OUTPUT=${slow_file} -P ${CMAKE_CURRENT_SOURCE_DIR}/slow_labels.cmake
    VERBATIM)
  string(APPEND slow_includes "if(EXISTS \"${slow_file}\")\n  include(\"${slow_file}\")\nendif()\n")
endforeach()
# read by ctest after every program's test cases
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/slow_labels_include.cmake "${slow_includes}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/slow_labels_include.cmake)

# test_lab checks the lab's C API natively too
if(CPGWALK_EMXX)
  target_sources(test_lab PRIVATE ${CMAKE_SOURCE_DIR}/src/lab/wasm/lab_api.cpp)
endif()

# benchmarks: built with the tests, run by `make bench`, never by ctest
add_executable(bench_cpg bench/bench_cpg.cpp)
target_link_libraries(bench_cpg PRIVATE cpgwalk_core)
add_executable(bench_walk bench/bench_walk.cpp)
target_link_libraries(bench_walk PRIVATE cpgwalk_core)
cpgwalk_walking_program(bench_walk)
add_dependencies(bench_walk cpgwalk)
if(CPGWALK_SIMBODY_DIR)
  set(simbody_source 1)
else()
  set(simbody_source 0)
endif()
set(project_flags "${CMAKE_CXX_FLAGS_RELEASE}, the per-sample code -O3")
target_compile_definitions(bench_walk PRIVATE
  CPGWALK_BINARY="$<TARGET_FILE:cpgwalk>"
  CPGWALK_BENCH_TMP="${CMAKE_BINARY_DIR}/bench-tmp"
  CPGWALK_SIMBODY_VERSION="${Simbody_VERSION}"
  CPGWALK_SIMBODY_BUILD="${CPGWALK_SIMBODY_BUILD}"
  CPGWALK_SIMBODY_SOURCE=${simbody_source}
  CPGWALK_PROJECT_FLAGS="${project_flags}")

# style: every C++ file as .clang-format has it (when the machine has clang-format)
find_program(CLANG_FORMAT_PROGRAM clang-format)
if(CLANG_FORMAT_PROGRAM)
  file(GLOB_RECURSE CPGWALK_STYLE_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/src/*.cpp ${CMAKE_SOURCE_DIR}/src/*.hpp
       ${CMAKE_SOURCE_DIR}/experiments/*.cpp ${CMAKE_SOURCE_DIR}/experiments/*.hpp
       ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/*.hpp)
  add_test(NAME style.clang-format
           COMMAND ${CLANG_FORMAT_PROGRAM} --dry-run -Werror ${CPGWALK_STYLE_SOURCES})
endif()

# the layers: no file includes a header of a layer above its own (CMakeLists.txt)
add_test(NAME style.layers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 "-DMODEL=${CPGWALK_LAYER_MODEL}" "-DANALYSIS=${CPGWALK_LAYER_ANALYSIS}"
                 "-DAPP=${CPGWALK_LAYER_APP}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
# ... and refuses two folders that include each other (tests/data/layer-cycle: first/a.hpp and
# second/b.hpp include each other; the later one is named)
add_test(NAME style.layers.refuse_cycle
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/layer-cycle
                 "-DMODEL=first;second" -DANALYSIS= -DAPP= -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(style.layers.refuse_cycle PROPERTIES PASS_REGULAR_EXPRESSION
                     "src/first/a.hpp: #include \"second/b.hpp\": 'second' comes after 'first'")

# the Python module and the lessons (src/python), where the build has the module: the module's
# numbers against the program's files, the solution notebooks executed (nbclient), the grader
if(TARGET cpgwalk_python)
  set(python_env PYTHONPATH=${CMAKE_BINARY_DIR}/python CPGWALK_BINARY=$<TARGET_FILE:cpgwalk>
      MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1 PYDEVD_DISABLE_FILE_VALIDATION=1)
  foreach(suite module notebooks)
    add_test(NAME python.${suite}
             COMMAND ${CMAKE_COMMAND} -E env ${python_env}
                     ${Python_EXECUTABLE} -m unittest -v test_${suite}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  endforeach()
endif()

# every rerun line of every program's outputs run as printed, in a folder of its own that holds
# only what it reads: the same bytes (tests/rerun-as-printed.sh says how)
add_test(NAME rerun.as_printed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rerun-as-printed.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/test-tmp/rerun-as-printed)
set_tests_properties(rerun.as_printed PROPERTIES LABELS slow)

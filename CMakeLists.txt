cmake_minimum_required(VERSION 3.18)
project(cpgwalk VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Simbody: Debian's package by default, or the -DNDEBUG source build of `make simbody-release`
# (tools/simbody-release.sh) when CPGWALK_SIMBODY_DIR names its install folder.
set(CPGWALK_SIMBODY_DIR "" CACHE PATH "install folder of a Simbody built with -DNDEBUG (empty: Debian's package)")

# Some SimTK class layouts depend on NDEBUG, and a client whose NDEBUG differs from the
# library's crashes in realizeTopology() (simbody issue #701). Debian's Simbody 3.7 is compiled
# without NDEBUG, so with it Release means -O2 and -UNDEBUG is forced on every target; with
# the source build every target gets -DNDEBUG, as the library has.
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g")
if(CPGWALK_SIMBODY_DIR)
  add_compile_options(-Wall -Wextra -DNDEBUG)
else()
  add_compile_options(-Wall -Wextra -UNDEBUG)
endif()

# Warnings are errors in the project's own code (every target here; Simbody's and the other
# libraries' headers are system headers, whose warnings the compiler does not report). A
# compiler that warns where GCC 12 does not: -DCPGWALK_WERROR=OFF.
option(CPGWALK_WERROR "treat warnings in the project's code as errors" ON)
if(CPGWALK_WERROR)
  add_compile_options(-Werror)
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer (`make test-sanitize` builds build/sanitize
# with this): every target at -O1, the first undefined behaviour fatal; the libraries (Simbody
# included) are used as installed, not instrumented. -g1 (line tables: the reports' stacks name
# file and line) compiles in half the time of -g. GCC 12 under the sanitizers warns of
# uninitialized values that are not (libstdc++'s std::regex, in Catch2), hence
# -Wno-maybe-uninitialized here.
option(CPGWALK_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer, -O1" OFF)
if(CPGWALK_SANITIZE)
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -g1")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

# ccache, when the machine has it, makes rebuilds after a checkout cheap (optional)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(CPGWALK_SIMBODY_DIR)
  find_package(Simbody REQUIRED PATHS ${CPGWALK_SIMBODY_DIR} NO_DEFAULT_PATH)
  if(NOT Simbody_LIBRARIES AND Simbody_STATIC_LIBRARIES)  # static, as simbody-release.sh builds
    set(Simbody_LIBRARIES ${Simbody_STATIC_LIBRARIES})
  endif()
  # the link flags of that build (tools/simbody-release.sh): CPGWALK_SIMBODY_LTO_FLAGS for the
  # programs that walk (cpgwalk_walking_program below), or link options for every program
  include(${CPGWALK_SIMBODY_DIR}/cpgwalk-simbody.cmake OPTIONAL)
  file(STRINGS ${CPGWALK_SIMBODY_DIR}/FLAGS CPGWALK_SIMBODY_BUILD LIMIT_COUNT 1)
  set(CPGWALK_SIMBODY_BUILD "source build in ${CPGWALK_SIMBODY_DIR}: ${CPGWALK_SIMBODY_BUILD}")
else()
  find_package(Simbody REQUIRED)
  set(CPGWALK_SIMBODY_BUILD "Debian package libsimbody-dev (compiled without NDEBUG)")
endif()
message(STATUS "Simbody ${Simbody_VERSION}: ${CPGWALK_SIMBODY_BUILD}")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem system)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(Threads REQUIRED)  # the map runner's jobs, the log's second formatting thread

# version string: project version plus `git describe`, regenerated at every build
set(CPGWALK_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/cpgwalk/version.hpp)
add_custom_target(cpgwalk_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${CPGWALK_VERSION_HEADER} -P ${CMAKE_SOURCE_DIR}/src/version.cmake
  BYPRODUCTS ${CPGWALK_VERSION_HEADER})

# data files embedded as strings (src/params/embed.cmake): the parameter file, parsed by
# defaultParams(), and the walk variants, parsed by getVariants()
function(cpgwalk_embed file name header)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/generated/cpgwalk/${header}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_SOURCE_DIR}/${file} -DSOURCE=${file} -DNAME=${name}
            -DOUTPUT=${CMAKE_BINARY_DIR}/generated/cpgwalk/${header}
            -P ${CMAKE_SOURCE_DIR}/src/params/embed.cmake
    DEPENDS ${CMAKE_SOURCE_DIR}/${file} ${CMAKE_SOURCE_DIR}/src/params/embed.cmake
            ${CMAKE_SOURCE_DIR}/src/write_if_changed.cmake)
  set(CPGWALK_EMBEDDED ${CPGWALK_EMBEDDED} ${CMAKE_BINARY_DIR}/generated/cpgwalk/${header}
      PARENT_SCOPE)
endfunction()
cpgwalk_embed(data/params/paper.toml kPaperTomlText paper_toml.hpp)
cpgwalk_embed(data/params/variants.toml kVariantsTomlText variants_toml.hpp)
cpgwalk_embed(data/params/ladder.toml kLadderTomlText ladder_toml.hpp)
cpgwalk_embed(data/params/claims.toml kClaimsTomlText claims_toml.hpp)
# the browser pages of `cpgwalk view` and `cpgwalk lab`, as the files they are
cpgwalk_embed(src/view/viewer.html kViewerPageHtml viewer_page_html.hpp)
cpgwalk_embed(src/view/page-errors.html kPageErrorsHtml page_errors_html.hpp)
cpgwalk_embed(src/lab/lab.html kLabPageHtml lab_page_html.hpp)
# the checks' fingerprint (src/fingerprint.cmake): what a ladder judgement must have been made with
file(GLOB CPGWALK_CHECK_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/report/*.cpp
     ${CMAKE_SOURCE_DIR}/src/report/*.hpp ${CMAKE_SOURCE_DIR}/src/gait/*.cpp
     ${CMAKE_SOURCE_DIR}/src/gait/*.hpp)
# how the report shows the judgements is not part of them
list(FILTER CPGWALK_CHECK_FILES EXCLUDE REGEX "src/report/ladder(_search)?_section\\.(cpp|hpp)$")
list(SORT CPGWALK_CHECK_FILES)
list(APPEND CPGWALK_CHECK_FILES ${CMAKE_SOURCE_DIR}/data/params/paper.toml
     ${CMAKE_SOURCE_DIR}/data/params/variants.toml)
string(REPLACE ";" "|" CPGWALK_CHECK_LIST "${CPGWALK_CHECK_FILES}")
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/generated/cpgwalk/checks_fingerprint.hpp
  COMMAND ${CMAKE_COMMAND} "-DFILES=${CPGWALK_CHECK_LIST}" -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/cpgwalk/checks_fingerprint.hpp
          -P ${CMAKE_SOURCE_DIR}/src/fingerprint.cmake
  VERBATIM
  DEPENDS ${CPGWALK_CHECK_FILES} ${CMAKE_SOURCE_DIR}/src/fingerprint.cmake
          ${CMAKE_SOURCE_DIR}/src/write_if_changed.cmake)
set(CPGWALK_EMBEDDED ${CPGWALK_EMBEDDED} ${CMAKE_BINARY_DIR}/generated/cpgwalk/checks_fingerprint.hpp)

# The layers, as link targets (src/README.md, "Layers"); a layer's sources include its own and
# lower layers' headers only (the ctest style.layers checks every #include):
#   cpgwalk_util      src/util                    helpers (parallel jobs, crossings, random draws,
#                                                 reading an input file whole)
#   cpgwalk_model     params linalg cpg contact robot control io sim
#                     the paper's model and its loop; a walk's record, never its verdict
#   cpgwalk_analysis  files gait optim analysis ladder report
#                     output files and their sidecars, the gait measures, the one rule that
#                     judges a walk, maps, searches, claims
#   cpgwalk_app       tools plot view exercise lab app
#                     the command-line tools, figures, the viewer, coursework, the CPG lab's
#                     page, the options
# Each list is in order: a folder includes its own headers and those of the folders before it
# (in its layer or a lower one), never one after it, so that no two folders include each other.
set(CPGWALK_LAYER_MODEL params linalg cpg contact robot control io sim)
set(CPGWALK_LAYER_ANALYSIS files gait optim analysis ladder report)
set(CPGWALK_LAYER_APP tools plot view exercise lab app)
function(cpgwalk_layer_sources out)
  set(files "")
  foreach(dir ${ARGN})
    file(GLOB dir_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${dir}/*.cpp)
    list(APPEND files ${dir_files})
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()
cpgwalk_layer_sources(CPGWALK_MODEL_SOURCES ${CPGWALK_LAYER_MODEL})
cpgwalk_layer_sources(CPGWALK_ANALYSIS_SOURCES ${CPGWALK_LAYER_ANALYSIS})
cpgwalk_layer_sources(CPGWALK_APP_SOURCES ${CPGWALK_LAYER_APP})
# every folder of src/ is in one layer (or is src/cli, the program, or src/python, the module)
file(GLOB CPGWALK_SRC_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/src/*)
foreach(dir ${CPGWALK_SRC_DIRS})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND NOT name IN_LIST CPGWALK_LAYER_MODEL
     AND NOT name IN_LIST CPGWALK_LAYER_ANALYSIS AND NOT name IN_LIST CPGWALK_LAYER_APP
     AND NOT name STREQUAL "util" AND NOT name STREQUAL "cli" AND NOT name STREQUAL "python")
    message(FATAL_ERROR "src/${name}: in no layer; add it to one of CPGWALK_LAYER_* in CMakeLists.txt")
  endif()
endforeach()

# the code that runs at every sample of a walk at -O3: on x86-64 without -march (no FMA) and
# without -ffast-math it keeps every floating-point result of -O2 (the outputs are
# byte-identical) and the walk takes 2.4 % fewer instructions (the speed work); elsewhere -O3 only
# brings GCC's false -Wstringop-overflow
if(NOT CPGWALK_SANITIZE)
  set_source_files_properties(${CPGWALK_MODEL_SOURCES} PROPERTIES
                              COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")
endif()

# LAPACK's small LU and inverse, operation for operation (src/linalg/small_lapack.hpp): no
# floating-point contraction there whatever the flags, and its dgetrf_/dgetri_ linked into every
# program and exported, so that Simbody's calls find them before liblapack's
set_property(SOURCE ${CMAKE_SOURCE_DIR}/src/linalg/small_lapack.cpp APPEND PROPERTY COMPILE_OPTIONS
             -ffp-contract=off)

cpgwalk_layer_sources(CPGWALK_UTIL_SOURCES util)
add_library(cpgwalk_util STATIC ${CPGWALK_UTIL_SOURCES})
target_include_directories(cpgwalk_util PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(cpgwalk_util PUBLIC fmt::fmt Threads::Threads)

add_library(cpgwalk_model STATIC ${CPGWALK_MODEL_SOURCES} ${CPGWALK_EMBEDDED})
add_dependencies(cpgwalk_model cpgwalk_version)
target_include_directories(cpgwalk_model PUBLIC ${CMAKE_SOURCE_DIR}/src
                                               ${CMAKE_BINARY_DIR}/generated)
target_include_directories(cpgwalk_model SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(cpgwalk_model PUBLIC cpgwalk_util ${Simbody_LIBRARIES} Eigen3::Eigen
                      Boost::iostreams Boost::filesystem Boost::system
                      tomlplusplus::tomlplusplus fmt::fmt Threads::Threads)
target_link_options(cpgwalk_model INTERFACE -Wl,--undefined=dgetrf_,--undefined=dgetri_
                    -Wl,--export-dynamic-symbol=dgetrf_,--export-dynamic-symbol=dgetri_)

add_library(cpgwalk_analysis STATIC ${CPGWALK_ANALYSIS_SOURCES})
target_link_libraries(cpgwalk_analysis PUBLIC cpgwalk_model cpgwalk_util)

# The CPG lab (`cpgwalk lab`, src/lab/): the lab's C API (src/lab/wasm/lab_api.cpp) with the CPG
# code it runs (src/cpg, src/control/controllers.cpp: no Simbody, no parameter-file parser),
# compiled to WebAssembly by Emscripten's em++ when the machine has it (Debian's `emscripten`, an
# optional package of `make deps`). Its JavaScript, with the wasm inlined as base64
# (-sSINGLE_FILE), is embedded in the program as kLabModuleJs (cpgwalk/lab_module_js.hpp, by
# src/params/embed.cmake); without em++ the string is empty and `cpgwalk lab` says to install
# Emscripten. The page compiles the module synchronously when it loads (a headless browser's
# virtual time does not wait for an asynchronous compile); the module has no assert() (-DNDEBUG;
# the native build and its tests keep them), and the file names in its exceptions' messages are
# relative (-ffile-prefix-map), so that the page does not depend on the checkout's folder.
# Debian's Emscripten 3.1.6 ships its system libraries prebuilt in a read-only ("frozen") cache,
# which every user can read, so nothing is built into it; CPGWALK_EM_CACHE names another cache
# folder (for an Emscripten that builds its libraries on first use: a folder of the build, e.g.
# -DCPGWALK_EM_CACHE=$PWD/build/emscripten-cache). Debian's emscripten runs its JavaScript tools
# with node and Debian's node modules (acorn): NODE_PATH names their folder for a node that is
# not Debian's.
find_program(CPGWALK_EMXX em++)
set(CPGWALK_EM_CACHE "" CACHE PATH "Emscripten's cache folder for the lab (empty: Emscripten's own)")
set(CPGWALK_LAB_HEADER ${CMAKE_BINARY_DIR}/generated/cpgwalk/lab_module_js.hpp)
if(CPGWALK_EMXX)
  message(STATUS "the lab (cpgwalk lab): compiled to WebAssembly by ${CPGWALK_EMXX}")
  # the header-only libraries the CPG code includes, each as a link in a folder of its own (the
  # machine's /usr/include would shadow Emscripten's C library)
  set(lab_include ${CMAKE_BINARY_DIR}/lab/include)
  file(MAKE_DIRECTORY ${lab_include})
  foreach(header boost/numeric/odeint.hpp fmt/format.h Eigen/Core)
    string(REGEX MATCH "^[^/]+" top ${header})
    find_path(CPGWALK_LAB_${top}_DIR ${header} PATH_SUFFIXES eigen3 REQUIRED)
    file(CREATE_LINK ${CPGWALK_LAB_${top}_DIR}/${top} ${lab_include}/${top} SYMBOLIC)
  endforeach()
  set(lab_sources src/lab/wasm/lab_api.cpp src/cpg/analysis.cpp src/cpg/network.cpp
      src/cpg/summary.cpp src/control/controllers.cpp)
  list(TRANSFORM lab_sources PREPEND ${CMAKE_SOURCE_DIR}/)
  file(GLOB lab_headers ${CMAKE_SOURCE_DIR}/src/cpg/*.hpp ${CMAKE_SOURCE_DIR}/src/control/*.hpp
       ${CMAKE_SOURCE_DIR}/src/params/params.hpp ${CMAKE_SOURCE_DIR}/src/params/units.hpp
       ${CMAKE_SOURCE_DIR}/src/robot/joints.hpp)
  set(lab_exports _lab_error _lab_set _lab_ready _lab_summary _lab_summary_text _lab_reset
      _lab_advance _lab_time _lab_theta_hat _lab_live_period)
  string(REPLACE ";" "," lab_exports "${lab_exports}")
  set(lab_env NODE_PATH=/usr/share/nodejs)
  if(CPGWALK_EM_CACHE)
    list(APPEND lab_env EM_CACHE=${CPGWALK_EM_CACHE} EM_FROZEN_CACHE=0)
  endif()
  set(lab_werror "")
  if(CPGWALK_WERROR)
    set(lab_werror -Werror)
  endif()
  set(lab_js ${CMAKE_BINARY_DIR}/lab/cpgwalk-lab.js)
  add_custom_command(OUTPUT ${lab_js}
    COMMAND ${CMAKE_COMMAND} -E env ${lab_env}
            ${CPGWALK_EMXX} -std=c++17 -O2 -DNDEBUG -Wall -Wextra ${lab_werror} -DFMT_HEADER_ONLY
            -ffile-prefix-map=${CMAKE_SOURCE_DIR}/= -ffile-prefix-map=${lab_include}=include
            -I${CMAKE_SOURCE_DIR}/src -isystem ${lab_include} ${lab_sources}
            -sMODULARIZE=1 -sEXPORT_NAME=createCpgLab -sENVIRONMENT=web -sSINGLE_FILE=1
            -sWASM_ASYNC_COMPILATION=0
            -sALLOW_MEMORY_GROWTH=1 -sEXPORTED_FUNCTIONS=${lab_exports}
            -sEXPORTED_RUNTIME_METHODS=cwrap,UTF8ToString -o ${lab_js}
    DEPENDS ${lab_sources} ${lab_headers}
    COMMENT "the lab: the CPG code to WebAssembly (em++)"
    VERBATIM)
  add_custom_command(OUTPUT ${CPGWALK_LAB_HEADER}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${lab_js} "-DSOURCE=src/lab/wasm by em++"
            -DNAME=kLabModuleJs -DOUTPUT=${CPGWALK_LAB_HEADER}
            -P ${CMAKE_SOURCE_DIR}/src/params/embed.cmake
    DEPENDS ${lab_js} ${CMAKE_SOURCE_DIR}/src/params/embed.cmake
            ${CMAKE_SOURCE_DIR}/src/write_if_changed.cmake
    VERBATIM)
else()
  message(STATUS "the lab (cpgwalk lab, test_lab): skipped, Emscripten's em++ not found "
                 "(apt-get install emscripten, or make deps as root)")
  include(${CMAKE_SOURCE_DIR}/src/write_if_changed.cmake)
  write_if_changed(${CPGWALK_LAB_HEADER} "#pragma once\n// no lab: Emscripten was not found\nnamespace cpgwalk {\ninline constexpr const char kLabModuleJs[] = \"\";\n}  // namespace cpgwalk\n")
endif()

add_library(cpgwalk_app STATIC ${CPGWALK_APP_SOURCES} ${CPGWALK_LAB_HEADER})
target_link_libraries(cpgwalk_app PUBLIC cpgwalk_analysis CLI11::CLI11)

# everything, for the program, the experiments and the tests
add_library(cpgwalk_core INTERFACE)
target_link_libraries(cpgwalk_core INTERFACE cpgwalk_app)

file(GLOB CPGWALK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
# the programs whose speed is measured (the walk, its benchmark) are linked with the link-time
# optimisation of the source build of Simbody when it has one: its static libraries carry both
# machine code (for every other program) and the compiler's intermediate code for this link
function(cpgwalk_walking_program target)
  if(CPGWALK_SIMBODY_LTO_FLAGS)
    separate_arguments(flags UNIX_COMMAND "${CPGWALK_SIMBODY_LTO_FLAGS}")
    # -Wno-odr: Simbody's IpOpt declares LAPACK's routines unlike SimTKlapack.h does, which only
    # a link-time optimisation sees (Simbody's code, not the project's)
    target_link_options(${target} PRIVATE ${flags} -Wno-odr -Wno-lto-type-mismatch)
  endif()
endfunction()

add_executable(cpgwalk ${CPGWALK_CLI_SOURCES})
target_link_libraries(cpgwalk PRIVATE cpgwalk_core)
cpgwalk_walking_program(cpgwalk)

# The Python module (src/python/): pybind11 over the same libraries, built into
# <build>/python/cpgwalk with the package's Python files, for Debian's python3 (numpy,
# nbclient and matplotlib are Debian's too: `make deps`). A shared module needs
# position-independent code in the libraries it links, hence the libraries of this build are
# compiled with -fPIC (-fno-semantic-interposition keeps GCC's inlining across their functions;
# the numbers are the same bytes). Not with the source-built Simbody (static, not PIC) nor under
# the sanitizers (an instrumented module needs the runtime preloaded into python3).
set(CPGWALK_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the python3 the module is built for")
option(CPGWALK_PYTHON "build the Python module (src/python)" ON)
if(CPGWALK_PYTHON AND NOT CPGWALK_SIMBODY_DIR AND NOT CPGWALK_SANITIZE
   AND EXISTS ${CPGWALK_PYTHON_EXECUTABLE})
  set(Python_EXECUTABLE ${CPGWALK_PYTHON_EXECUTABLE})
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG)
endif()
if(pybind11_FOUND)
  message(STATUS "the Python module: ${CMAKE_BINARY_DIR}/python/cpgwalk for ${Python_EXECUTABLE}")
  foreach(lib cpgwalk_util cpgwalk_model cpgwalk_analysis cpgwalk_app)
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
  endforeach()
  pybind11_add_module(cpgwalk_python MODULE ${CMAKE_SOURCE_DIR}/src/python/module.cpp)
  target_link_libraries(cpgwalk_python PRIVATE cpgwalk_core)
  set(CPGWALK_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/cpgwalk)
  set_target_properties(cpgwalk_python PROPERTIES OUTPUT_NAME _core
                        LIBRARY_OUTPUT_DIRECTORY ${CPGWALK_PYTHON_DIR})
  file(GLOB CPGWALK_PY_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/cpgwalk/*.py)
  set(copies "")
  foreach(py ${CPGWALK_PY_FILES})
    get_filename_component(name ${py} NAME)
    add_custom_command(OUTPUT ${CPGWALK_PYTHON_DIR}/${name}
                       COMMAND ${CMAKE_COMMAND} -E copy ${py} ${CPGWALK_PYTHON_DIR}/${name}
                       DEPENDS ${py})
    list(APPEND copies ${CPGWALK_PYTHON_DIR}/${name})
  endforeach()
  add_custom_target(cpgwalk_python_files ALL DEPENDS ${copies})
  add_dependencies(cpgwalk_python cpgwalk_python_files)
else()
  message(STATUS "the Python module: skipped (Debian's pybind11-dev and python3-dev, or "
                 "CPGWALK_PYTHON=OFF, the source-built Simbody or the sanitizers)")
endif()

enable_testing()
add_subdirectory(experiments)
add_subdirectory(tests)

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

file(GLOB CPGWALK_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*/*.cpp)
list(FILTER CPGWALK_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
# the code that runs at every sample of a walk at -O3: on x86-64 without -march (no FMA) and
# without -ffast-math it keeps every floating-point result of -O2 (the outputs are
# byte-identical) and the walk takes 2.4 % fewer instructions (the speed work); elsewhere -O3 only
# brings GCC's false -Wstringop-overflow
set(CPGWALK_HOT_SOURCES ${CPGWALK_CORE_SOURCES})
list(FILTER CPGWALK_HOT_SOURCES INCLUDE REGEX "/src/(contact|control|cpg|io|robot|sim)/")
if(NOT CPGWALK_SANITIZE)
  set_source_files_properties(${CPGWALK_HOT_SOURCES} PROPERTIES
                              COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")
endif()
add_library(cpgwalk_core STATIC ${CPGWALK_CORE_SOURCES} ${CPGWALK_EMBEDDED})
add_dependencies(cpgwalk_core cpgwalk_version)
target_include_directories(cpgwalk_core PUBLIC ${CMAKE_SOURCE_DIR}/src
                                              ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(cpgwalk_core PUBLIC ${Simbody_LIBRARIES} Eigen3::Eigen
                      Boost::iostreams Boost::filesystem Boost::system
                      tomlplusplus::tomlplusplus CLI11::CLI11 fmt::fmt Threads::Threads)
target_include_directories(cpgwalk_core SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})

file(GLOB CPGWALK_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(cpgwalk ${CPGWALK_CLI_SOURCES})
target_link_libraries(cpgwalk PRIVATE cpgwalk_core)

enable_testing()
add_subdirectory(experiments)
add_subdirectory(tests)

# Writes the version header from the project version and `git describe`, at every build, and
# touches it only when the text changes (so an unchanged tree does not rebuild).
include(${CMAKE_CURRENT_LIST_DIR}/write_if_changed.cmake)
execute_process(COMMAND git describe --always --dirty --abbrev=10
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GIT)
  set(GIT "nogit")
endif()
set(TEXT "#pragma once\n// generated at build time by src/version.cmake\nnamespace cpgwalk {\ninline constexpr const char* kVersion = \"${VERSION}+${GIT}\";\n}  // namespace cpgwalk\n")
write_if_changed(${OUTPUT} "${TEXT}")

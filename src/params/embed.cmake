# Embeds a data file in the program as a string: -DINPUT=<file> -DSOURCE=<its path in the
# repository> -DNAME=<C++ name> -DOUTPUT=<header>. For data/params/paper.toml (kPaperTomlText,
# parsed by defaultParams(), so that the file is the one source of every default value, unit
# and note) and data/params/variants.toml (kVariantsTomlText, parsed by getVariants()), and the
# lab's JavaScript module (kLabModuleJs, CMakeLists.txt). Run at build time whenever the file
# changes; touches the header only when its text changes.
include(${CMAKE_CURRENT_LIST_DIR}/../write_if_changed.cmake)
file(READ ${INPUT} TOML)
string(FIND "${TOML}" ")cpgwalk_toml\"" CLASH)
if(NOT CLASH EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )cpgwalk_toml\"")
endif()
set(TEXT "#pragma once\n// generated at build time by src/params/embed.cmake from ${SOURCE}\nnamespace cpgwalk {\ninline constexpr const char ${NAME}[] = R\"cpgwalk_toml(${TOML})cpgwalk_toml\";\n}  // namespace cpgwalk\n")
write_if_changed(${OUTPUT} "${TEXT}")

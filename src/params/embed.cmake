# Embeds data/params/paper.toml in the program as a string (generated/cpgwalk/paper_toml.hpp),
# so that the file is the one source of every default value, unit and note. Run at build time
# whenever the file changes; touches the header only when its text changes.
include(${CMAKE_CURRENT_LIST_DIR}/../write_if_changed.cmake)
file(READ ${INPUT} TOML)
string(FIND "${TOML}" ")cpgwalk_toml\"" CLASH)
if(NOT CLASH EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )cpgwalk_toml\"")
endif()
set(TEXT "#pragma once\n// generated at build time by src/params/embed.cmake from data/params/paper.toml\nnamespace cpgwalk {\ninline constexpr const char kPaperTomlText[] = R\"cpgwalk_toml(${TOML})cpgwalk_toml\";\n}  // namespace cpgwalk\n")
write_if_changed(${OUTPUT} "${TEXT}")

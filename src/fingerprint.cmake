# Writes the checks' fingerprint header: a SHA-256 over the text of the files that define how a
# claim is judged (the claims' checks, the gait measures and criteria, the variants, the
# parameter file), in the order given. A ladder judgement records the fingerprint it was made
# with; a judgement whose fingerprint is not the program's is older than a check and is not
# shown (src/report/ladder_section.hpp).
#   cmake -DFILES="a|b|..." -DSOURCE_DIR=... -DOUTPUT=... -P src/fingerprint.cmake
include(${CMAKE_CURRENT_LIST_DIR}/write_if_changed.cmake)
set(ALL "")
string(REPLACE "|" ";" FILES "${FILES}")
foreach(f IN LISTS FILES)
  file(SHA256 ${f} h)
  file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
  string(APPEND ALL "${rel} ${h}\n")
endforeach()
string(SHA256 FP "${ALL}")
string(SUBSTRING ${FP} 0 16 FP)
set(TEXT "#pragma once\n// generated at build time by src/fingerprint.cmake\nnamespace cpgwalk {\ninline constexpr const char* kChecksFingerprint = \"${FP}\";\n}  // namespace cpgwalk\n")
write_if_changed(${OUTPUT} "${TEXT}")

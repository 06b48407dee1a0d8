# cmake -DINPUT=file -DOUTPUT=file.cc -DHEADER=path/of/header.h -DFUNCTION=Name -DNAMESPACE=ns -P WsdfEmbedText.cmake
# Writes a C++ source whose function `std::string NAMESPACE::FUNCTION()` returns the text of INPUT. The text is
# split into raw string literals of at most 8000 bytes (ISO C++ compilers need support only 65536 bytes per
# literal; -Wpedantic warns past it), joined at run time. INPUT must not contain the delimiter )wsdf_text".
file(READ ${INPUT} text)
string(FIND "${text}" ")wsdf_text\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )wsdf_text\"")
endif()
string(LENGTH "${text}" length)
set(chunks "")
set(offset 0)
while(offset LESS length)
  string(SUBSTRING "${text}" ${offset} 8000 chunk)
  string(APPEND chunks "      R\"wsdf_text(${chunk})wsdf_text\",\n")
  math(EXPR offset "${offset} + 8000")
endwhile()
file(WRITE ${OUTPUT}.tmp "// Generated from ${INPUT} by cmake/WsdfEmbedText.cmake; do not edit.
#include \"${HEADER}\"

#include <string_view>

namespace ${NAMESPACE} {

std::string ${FUNCTION}() {
  static constexpr std::string_view kChunks[] = {
${chunks}  };
  std::string text;
  for (const std::string_view chunk : kChunks) text.append(chunk);
  return text;
}

}  // namespace ${NAMESPACE}
")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)

# cmake -DINPUT=file -DSYMBOL=name -DOUTPUT=out.cpp -P embed_text_script.cmake
file(READ ${INPUT} content)
string(FIND "${content}" ")mm_embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter")
endif()
file(WRITE ${OUTPUT}
  "// Generated from ${INPUT}; do not edit.\n"
  "namespace mm { extern const char ${SYMBOL}[]; const char ${SYMBOL}[] = R\"mm_embed(${content})mm_embed\"; }\n")

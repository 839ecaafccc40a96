# Embeds a text file in the binary at build time, so programs run from any
# directory. The .cpp is regenerated whenever the file changes.
set(MM_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_text_script.cmake)

function(mm_embed_text input symbol output)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DSYMBOL=${symbol}
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${output} -P ${MM_EMBED_SCRIPT}
    DEPENDS ${input} ${MM_EMBED_SCRIPT}
    COMMENT "Embedding ${input}")
endfunction()

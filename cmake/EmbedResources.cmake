# Embeds text resources (shaders) into the binary at build time, so the executable needs no data folder.
# tfs_embed_resources(TARGET <target> NAMESPACE <ns> FILES <abs paths...>) generates a source file that
# defines `std::string_view <ns>::resource(std::string_view name)` over the given files.
set(TFS_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_file.cmake)

function(tfs_embed_resources)
  cmake_parse_arguments(ARG "" "TARGET;NAMESPACE" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${ARG_TARGET}_resources.cpp)
  # A list cannot pass through the shell intact; join it with '|' and split it in the script.
  string(REPLACE ";" "|" files "${ARG_FILES}")
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DNS=${ARG_NAMESPACE} "-DFILES=${files}" -P ${TFS_EMBED_SCRIPT}
    DEPENDS ${ARG_FILES} ${TFS_EMBED_SCRIPT}
    COMMENT "Embedding resources into ${ARG_TARGET}"
    VERBATIM)
  target_sources(${ARG_TARGET} PRIVATE ${out})
endfunction()

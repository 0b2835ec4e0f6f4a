# phri_generate_idl(OUT_SOURCES OUT_DIR idl...): run fastddsgen at build time into the build tree.
# Generated type support is never committed; it is regenerated whenever an .idl changes.
find_program(FASTDDSGEN fastddsgen REQUIRED)
function(phri_generate_idl out_sources out_dir)
  set(sources)
  foreach(idl ${ARGN})
    get_filename_component(name ${idl} NAME_WE)
    set(gen ${out_dir}/${name}.cxx ${out_dir}/${name}.h
            ${out_dir}/${name}PubSubTypes.cxx ${out_dir}/${name}PubSubTypes.h)
    add_custom_command(
      OUTPUT ${gen}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
      COMMAND ${FASTDDSGEN} -typeros2 -replace -cs -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${out_dir} ${idl}
      DEPENDS ${idl} ${PHRI_IDL_ALL}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
      COMMENT "fastddsgen ${name}.idl"
      VERBATIM)
    list(APPEND sources ${out_dir}/${name}.cxx ${out_dir}/${name}PubSubTypes.cxx)
  endforeach()
  set(${out_sources} ${sources} PARENT_SCOPE)
endfunction()

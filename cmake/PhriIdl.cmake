# phri_generate_idl(OUT_SOURCES OUT_DIR idl...): run fastddsgen at build time into the build tree.
# Generated type support is never committed; it is regenerated whenever an .idl changes.
# One fastddsgen run for all the files: fastddsgen 2.3 also writes the code of every file an IDL
# includes (base.idl rewrites common.h), so one command per file had up to eight processes
# rewriting common.* in a parallel build while other rules compiled against it (likely why a build
# after make test once re-ran a generation and rebuilt half the tree).
find_program(FASTDDSGEN fastddsgen REQUIRED)
function(phri_generate_idl out_sources out_dir)
  set(sources)
  set(outputs)
  foreach(idl ${ARGN})
    get_filename_component(name ${idl} NAME_WE)
    list(APPEND outputs ${out_dir}/${name}.cxx ${out_dir}/${name}.h
                        ${out_dir}/${name}PubSubTypes.cxx ${out_dir}/${name}PubSubTypes.h)
    list(APPEND sources ${out_dir}/${name}.cxx ${out_dir}/${name}PubSubTypes.cxx)
  endforeach()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${FASTDDSGEN} -typeros2 -replace -cs -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${out_dir} ${ARGN}
    # Every output at least as new as the run's end (an include rewritten early by one file's pass
    # and not again would be older than the outputs written after it).
    COMMAND ${CMAKE_COMMAND} -E touch ${outputs}
    DEPENDS ${ARGN}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "fastddsgen (${CMAKE_CURRENT_SOURCE_DIR})"
    VERBATIM)
  set(${out_sources} ${sources} PARENT_SCOPE)
endfunction()

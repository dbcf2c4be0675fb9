# Generates C++ from IDL with fastddsgen into the build tree (never into the source tree).
#
# fastddsgen writes the files of every *included* IDL next to the main file's, so generating
# several IDLs of one package in parallel races on those copies. We therefore run one script
# (cmake/run_fastddsgen.cmake) that generates each file into a scratch folder and copies only
# the main file's four outputs to <out>/<pkg>/msg/, mirroring the IDL include paths.
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

function(coopnav_generate_idl)
  cmake_parse_arguments(ARG "" "IDL_ROOT;OUT_DIR;SOURCES_VAR" "IDLS" ${ARGN})
  set(outputs)
  set(idl_abs)
  foreach(rel ${ARG_IDLS})
    get_filename_component(dir ${rel} DIRECTORY)
    get_filename_component(name ${rel} NAME_WE)
    list(APPEND outputs
      ${ARG_OUT_DIR}/${dir}/${name}.h ${ARG_OUT_DIR}/${dir}/${name}.cxx
      ${ARG_OUT_DIR}/${dir}/${name}PubSubTypes.h ${ARG_OUT_DIR}/${dir}/${name}PubSubTypes.cxx)
    list(APPEND idl_abs ${ARG_IDL_ROOT}/${rel})
  endforeach()
  string(REPLACE ";" "," idl_list "${ARG_IDLS}")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -DFASTDDSGEN=${FASTDDSGEN_EXECUTABLE} -DIDL_ROOT=${ARG_IDL_ROOT}
            -DOUT_DIR=${ARG_OUT_DIR} -DIDLS=${idl_list}
            -P ${PROJECT_SOURCE_DIR}/cmake/run_fastddsgen.cmake
    DEPENDS ${idl_abs} ${PROJECT_SOURCE_DIR}/cmake/run_fastddsgen.cmake
    COMMENT "Generating C++ from IDL (fastddsgen -typeros2)"
    VERBATIM)
  set(sources)
  foreach(f ${outputs})
    if(f MATCHES "\\.cxx$")
      list(APPEND sources ${f})
    endif()
  endforeach()
  set(${ARG_SOURCES_VAR} ${sources} PARENT_SCOPE)
endfunction()

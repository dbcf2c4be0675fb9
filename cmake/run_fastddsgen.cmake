# Script mode helper for coopnav_generate_idl(); see CoopnavFastddsgen.cmake.
string(REPLACE "," ";" idls "${IDLS}")
set(scratch ${OUT_DIR}/.scratch)
foreach(rel ${idls})
  get_filename_component(dir ${rel} DIRECTORY)
  get_filename_component(name ${rel} NAME_WE)
  file(REMOVE_RECURSE ${scratch})
  file(MAKE_DIRECTORY ${scratch} ${OUT_DIR}/${dir})
  execute_process(
    # -t: fastddsgen's preprocessor output otherwise goes to /tmp/<Name>.idl.cc, shared by every
    # build on the machine; concurrent builds then generate each other's files.
    COMMAND ${FASTDDSGEN} -replace -typeros2 -cs -t ${scratch} -d ${scratch} -I ${IDL_ROOT}
            ${IDL_ROOT}/${rel}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR err MATCHES "ERROR")
    message(FATAL_ERROR "fastddsgen failed on ${rel}:\n${out}\n${err}")
  endif()
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
    if(NOT EXISTS ${scratch}/${name}${suffix})
      message(FATAL_ERROR "fastddsgen did not produce ${name}${suffix} for ${rel}:\n${out}")
    endif()
    file(COPY_FILE ${scratch}/${name}${suffix} ${OUT_DIR}/${dir}/${name}${suffix} ONLY_IF_DIFFERENT)
  endforeach()
endforeach()
file(REMOVE_RECURSE ${scratch})

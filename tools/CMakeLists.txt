# tools/report is built when present (metrics, pictures and summaries of simulation runs); the
# coopnav tool's sim and eval subcommands need it.
foreach(dir dds_exchange coopnav report sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

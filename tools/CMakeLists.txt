# tools/report (metrics, pictures and summaries of simulation runs) and tools/sim (the
# simulator) are libraries the coopnav tool's sim and eval subcommands use.
foreach(dir report sim dds_exchange coopnav config_doc)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

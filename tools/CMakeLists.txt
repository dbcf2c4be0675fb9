foreach(dir dds_exchange coopnav)
  add_subdirectory(${dir})
endforeach()

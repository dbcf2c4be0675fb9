foreach(dir dds_exchange coopnav config_doc)
  add_subdirectory(${dir})
endforeach()

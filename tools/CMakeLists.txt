foreach(dir dds_exchange)
  add_subdirectory(${dir})
endforeach()

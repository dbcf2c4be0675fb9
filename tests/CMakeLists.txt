foreach(dir common idl transport planner perception_bridge global recording daemon tools
        replay packaging security fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

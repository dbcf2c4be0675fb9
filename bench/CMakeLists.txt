# One subfolder per component; each builds its own benchmark binaries into build/bin.
find_package(benchmark REQUIRED)
foreach(dir transport planner perception_bridge global recording daemon tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# coopnav_idl: the C++ types fastddsgen generates from idl/ (build tree only). Nothing outside
# transport/ includes these headers; the rest of the code sees common/ value types.
file(GLOB_RECURSE _idls RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
list(SORT _idls)
set(COOPNAV_IDL_GEN_DIR ${CMAKE_BINARY_DIR}/generated/idl)
coopnav_generate_idl(IDL_ROOT ${CMAKE_CURRENT_SOURCE_DIR} OUT_DIR ${COOPNAV_IDL_GEN_DIR}
                     IDLS ${_idls} SOURCES_VAR _gen_sources)
add_library(coopnav_idl STATIC ${_gen_sources})
# Generated code: no -Werror, and its headers are SYSTEM so they do not trip our warnings.
target_include_directories(coopnav_idl SYSTEM PUBLIC ${COOPNAV_IDL_GEN_DIR})
target_link_libraries(coopnav_idl PUBLIC fastrtps fastcdr)
set_target_properties(coopnav_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(coopnav_idl PRIVATE -w)
set(COOPNAV_IDL_FILES ${_idls} PARENT_SCOPE)

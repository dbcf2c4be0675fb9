# coopnav_config_doc: generates docs/parameters.md from the configuration schema.
add_library(coopnav_config_doc_lib STATIC yaml_comments.cc parameter_reference.cc)
coopnav_common_settings(coopnav_config_doc_lib)
target_link_libraries(coopnav_config_doc_lib PUBLIC coopnav_common)

add_executable(coopnav_config_doc main.cc)
coopnav_common_settings(coopnav_config_doc)
target_link_libraries(coopnav_config_doc PRIVATE coopnav_config_doc_lib coopnav_navigator CLI11::CLI11)

# Rewrites the committed reference in the source tree.
add_custom_target(parameters_doc
  COMMAND coopnav_config_doc --config ${PROJECT_SOURCE_DIR}/config/coopnavd.yaml
          --robots ${PROJECT_SOURCE_DIR}/config/robots -o ${PROJECT_SOURCE_DIR}/docs/parameters.md
  COMMENT "Writing docs/parameters.md"
  VERBATIM)

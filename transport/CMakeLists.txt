# coopnav_transport: the Fast DDS layer. Participants from XML profiles, typed readers/writers
# over common/ value types, QoS per topic kind. The only library that sees generated types.
add_library(coopnav_transport STATIC participant.cc security.cc typed.cc convert.cc topic_discovery.cc)
coopnav_common_settings(coopnav_transport)
target_include_directories(coopnav_transport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coopnav_transport PUBLIC coopnav_common fastrtps fastcdr
                                         PRIVATE coopnav_idl OpenSSL::Crypto)
# convert.h is used by transport's own tests and tools that need the generated types.

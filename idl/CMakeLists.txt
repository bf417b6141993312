# idl: DDS topic types (fastddsgen at build time), the QoS profile and the ves_dds library.
#
#   ves_messages  header-only plain C++ mirrors of the topics + clamping (no DDS)
#   ves_idl       fastddsgen type support of vesvision.idl (generated into the build tree)
#   ves_dds       participant/reader/writer helpers, secure mode, SimBridge (sim side), FlightBridge

add_library(ves_messages INTERFACE)
# sim_node: for physics/common/command_code.hpp only (the Table 2 return codes; a header without
# dependencies, so flight_node still builds without any physics).
target_include_directories(ves_messages INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
                                                  ${PROJECT_SOURCE_DIR}/sim_node)

# --- generated type support ------------------------------------------------------------------
set(VES_IDL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(VES_IDL_GEN_SRCS ${VES_IDL_GEN_DIR}/vesvision.cxx ${VES_IDL_GEN_DIR}/vesvisionPubSubTypes.cxx)
set(VES_IDL_GEN_HDRS ${VES_IDL_GEN_DIR}/vesvision.h ${VES_IDL_GEN_DIR}/vesvisionPubSubTypes.h)
# -replace: without it fastddsgen silently keeps stale files (and still exits with 0).
add_custom_command(
  OUTPUT ${VES_IDL_GEN_SRCS} ${VES_IDL_GEN_HDRS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${VES_IDL_GEN_DIR}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -cs -d ${VES_IDL_GEN_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/vesvision.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vesvision.idl
  COMMENT "fastddsgen vesvision.idl"
  VERBATIM)
add_library(ves_idl STATIC ${VES_IDL_GEN_SRCS})
set_target_properties(ves_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Generated code: built without the project warnings, included as a system directory.
target_include_directories(ves_idl SYSTEM PUBLIC ${VES_IDL_GEN_DIR})
target_link_libraries(ves_idl PUBLIC fastrtps fastcdr)

# --- the QoS profile, embedded so every program works without a file path -----------------------
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/vesvision_qos.xml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/vesvision_qos.xml VES_QOS_XML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/qos_embedded.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/qos_embedded.cpp @ONLY)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/vesvision_qos.xml
               ${CMAKE_CURRENT_BINARY_DIR}/vesvision_qos.xml COPYONLY)

# --- ves_dds -----------------------------------------------------------------------------------
add_library(ves_dds STATIC
  dds_node.cpp dds_command_line.cpp dds_security.cpp dds_convert.cpp sim_bridge.cpp flight_bridge.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/qos_embedded.cpp)
set_target_properties(ves_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(ves_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ves_dds PUBLIC ves_messages ves_idl Threads::Threads
                      PRIVATE OpenSSL::Crypto)
ves_target_warnings(ves_dds)

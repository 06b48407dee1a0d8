# The live view: Foxglove WebSocket server + the daemon's own page, on one port (Boost.Beast).
set(page ${CMAKE_CURRENT_SOURCE_DIR}/live_view.html)
set(page_cc ${CMAKE_CURRENT_BINARY_DIR}/live_view_page.cc)
# Embedded at configure time (a change to the page re-runs cmake), so that the generated source is an
# ordinary file of wsdf_daemon_lib, which lives in the parent directory.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${page} ${PROJECT_SOURCE_DIR}/cmake/WsdfEmbedText.cmake)
execute_process(
  COMMAND ${CMAKE_COMMAND} -DINPUT=${page} -DOUTPUT=${page_cc} -DHEADER=daemon/live_view/live_view_page.h
          -DFUNCTION=LiveViewPageHtml -DNAMESPACE=wsdf::daemon -P ${PROJECT_SOURCE_DIR}/cmake/WsdfEmbedText.cmake
  RESULT_VARIABLE embed_result)
if(NOT embed_result EQUAL 0)
  message(FATAL_ERROR "embedding ${page} failed")
endif()
target_sources(wsdf_daemon_lib PRIVATE
  foxglove_messages.cc
  foxglove_schemas.cc
  foxglove_wire.cc
  live_map.cc
  live_view_channels.cc
  live_view_options.cc
  live_view_options_loader.cc
  live_view_outbox.cc
  live_view_server.cc
  live_view_server_requests.cc
  live_view_session.cc
  ${page_cc}
)
install(FILES ${page} DESTINATION ${WSDF_INSTALL_DATA_DIR}/live_view RENAME index.html)

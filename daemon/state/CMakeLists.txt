# Saved state (issue 9): the protobuf format of state files, its codec and atomic state files.
find_package(Protobuf REQUIRED)
find_package(ZLIB REQUIRED)

# The generated code is not ours: it gets no warning flags, and its headers are included as system headers.
add_library(wsdf_state_proto STATIC)
# Included as "slam_state.pb.h" (protoc names the header after the .proto's path relative to its directory).
protobuf_generate(TARGET wsdf_state_proto LANGUAGE cpp PROTOS slam_state.proto
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(wsdf_state_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${Protobuf_INCLUDE_DIRS})
target_link_libraries(wsdf_state_proto PUBLIC protobuf::libprotobuf)
set_target_properties(wsdf_state_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

target_sources(wsdf_daemon_lib PRIVATE
  slam_state_codec.cc
  slam_state_file.cc
  slam_state_proto_reader.cc
)
target_link_libraries(wsdf_daemon_lib PUBLIC wsdf_state_proto ZLIB::ZLIB)

#pragma once

#include <string_view>

namespace wsdf::daemon {

/// The Foxglove message types the live view sends.
enum class FoxgloveSchemaName { kPoseInFrame, kFrameTransform, kLaserScan, kGrid, kPosesInFrame };

/// The type's JSON schema (schemaEncoding "jsonschema"), exactly as @foxglove/schemas publishes it
/// (foxglove_schemas.cc is generated from that package by tests/tools/live_view/export_foxglove_schemas.js).
std::string_view FoxgloveSchema(FoxgloveSchemaName name);
/// The @foxglove/schemas release the schemas were copied from.
std::string_view FoxgloveSchemasVersion();

}  // namespace wsdf::daemon

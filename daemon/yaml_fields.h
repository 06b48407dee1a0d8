#pragma once

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace wsdf {

/// Strict reading of one YAML mapping into option structs: each `Read` takes an optional key, checks its
/// type, and remembers it; `Finish()` reports every key that was not read (a typo must not be silently
/// ignored). Errors name the full key path, e.g. `front_end.wsdf_lm.map.resolution_m: expected a number`.
/// yaml-cpp exceptions never leave this class. Not thread-safe.
class YamlFields {
 public:
  /// `node` must be a mapping (or null/absent, which reads as empty); `path` is its key path for errors.
  YamlFields(const YAML::Node& node, std::string path, std::vector<std::string>* errors);

  /// Reads `key` into `*value` if present; leaves the default otherwise. Records an error on a type mismatch.
  void Read(const std::string& key, double* value);
  void Read(const std::string& key, int* value);
  void Read(const std::string& key, bool* value);
  void Read(const std::string& key, std::string* value);
  /// A sequence of integers, e.g. `[7, 8]`.
  void Read(const std::string& key, std::vector<int>* values);
  /// A count (an integer in the file) of at least `min`; below it, an error ("must be >= min") and `*value`
  /// keeps its default.
  void ReadCount(const std::string& key, int min, std::size_t* value);
  /// An angle given in degrees in the file, stored in radians.
  void ReadDegrees(const std::string& key, double* value_rad);
  /// A sequence of angles in degrees, e.g. `[10, 20]`, stored in radians.
  void ReadDegrees(const std::string& key, std::vector<double>* values_rad);
  /// The nested mapping at `key` (empty if absent).
  YamlFields Child(const std::string& key);
  /// Records an error for `key` (e.g. a value out of range) with the full path.
  void Error(const std::string& key, const std::string& message);

  /// Records an error for each key of the mapping that no Read/Child asked for.
  void Finish();
  /// Finish(), then — only when this section read without errors — the options' own `Validate()`: its
  /// message, if any, is recorded under this section's key path (`live_view.port must be in [1, 65535]`).
  template <typename Options>
  void FinishAndValidate(const Options& options) {
    Finish();
    if (errors_->size() != errors_at_start_) return;
    if (const std::string error = options.Validate(); !error.empty()) {
      errors_->push_back(path_.empty() ? error : path_ + "." + error);
    }
  }

  const std::string& path() const { return path_; }

 private:
  std::optional<YAML::Node> Take(const std::string& key);
  std::string KeyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  YAML::Node node_;
  std::string path_;
  std::vector<std::string>* errors_;
  std::size_t errors_at_start_;
  std::set<std::string> used_;
};

}  // namespace wsdf

#include "daemon/yaml_fields.h"

#include <cmath>
#include <numbers>
#include <set>
#include <utility>

namespace wsdf {
namespace {

template <typename T>
bool Convert(const YAML::Node& node, T* value) {
  if (!node.IsScalar()) return false;
  try {
    *value = node.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

// A sequence of scalars of type T; false (and `*values` untouched) if the node or any item is not one.
template <typename T>
bool ConvertSequence(const YAML::Node& node, std::vector<T>* values) {
  if (!node.IsSequence()) return false;
  std::vector<T> parsed;
  for (const YAML::Node& item : node) {
    T value{};
    if (!Convert(item, &value)) return false;
    parsed.push_back(value);
  }
  *values = std::move(parsed);
  return true;
}

}  // namespace

YamlFields::YamlFields(const YAML::Node& node, std::string path, std::vector<std::string>* errors)
    : node_(node), path_(std::move(path)), errors_(errors), errors_at_start_(errors->size()) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    errors_->push_back((path_.empty() ? std::string("the document") : path_) + ": expected a mapping");
    node_ = YAML::Node();
  }
}

std::optional<YAML::Node> YamlFields::Take(const std::string& key) {
  used_.insert(key);
  if (!node_.IsMap()) return std::nullopt;
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) return std::nullopt;
  return child;
}

void YamlFields::Error(const std::string& key, const std::string& message) {
  errors_->push_back(KeyPath(key) + ": " + message);
}

void YamlFields::Read(const std::string& key, double* value) {
  const std::optional<YAML::Node> node = Take(key);
  if (!node) return;
  double parsed = 0.0;
  if (!Convert(*node, &parsed) || !std::isfinite(parsed)) return Error(key, "expected a finite number");
  *value = parsed;
}

void YamlFields::Read(const std::string& key, int* value) {
  const std::optional<YAML::Node> node = Take(key);
  if (!node) return;
  if (!Convert(*node, value)) Error(key, "expected an integer");
}

void YamlFields::Read(const std::string& key, bool* value) {
  const std::optional<YAML::Node> node = Take(key);
  if (!node) return;
  if (!Convert(*node, value)) Error(key, "expected true or false");
}

void YamlFields::Read(const std::string& key, std::string* value) {
  const std::optional<YAML::Node> node = Take(key);
  if (!node) return;
  if (!Convert(*node, value)) Error(key, "expected a string");
}

void YamlFields::Read(const std::string& key, std::vector<int>* values) {
  const std::optional<YAML::Node> node = Take(key);
  if (node && !ConvertSequence(*node, values)) Error(key, "expected a list of integers");
}

void YamlFields::ReadDegrees(const std::string& key, double* value_rad) {
  if (!node_.IsMap() || !node_[key].IsDefined() || node_[key].IsNull()) {
    used_.insert(key);
    return;
  }
  double degrees = 0.0;
  Read(key, &degrees);
  *value_rad = degrees * std::numbers::pi / 180.0;
}

void YamlFields::ReadDegrees(const std::string& key, std::vector<double>* values_rad) {
  const std::optional<YAML::Node> node = Take(key);
  std::vector<double> degrees;
  if (!node) return;
  if (!ConvertSequence(*node, &degrees)) return Error(key, "expected a list of numbers (degrees)");
  values_rad->clear();
  for (const double value : degrees) values_rad->push_back(value * std::numbers::pi / 180.0);
}

YamlFields YamlFields::Child(const std::string& key) {
  const std::optional<YAML::Node> node = Take(key);
  return YamlFields(node.value_or(YAML::Node()), KeyPath(key), errors_);
}

void YamlFields::ReadCount(const std::string& key, int min, std::size_t* value) {
  int read = static_cast<int>(*value);
  Read(key, &read);
  if (read < min) {
    Error(key, "must be >= " + std::to_string(min));
    return;
  }
  *value = static_cast<std::size_t>(read);
}

void YamlFields::Finish() {
  if (!node_.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    std::string key;
    if (!Convert(entry.first, &key)) {
      errors_->push_back(path_ + ": a key that is not a string");
      continue;
    }
    // yaml-cpp keeps both entries of a repeated key and lookups find the first: refuse it rather than
    // silently ignore the second.
    if (!seen.insert(key).second) errors_->push_back(KeyPath(key) + ": given more than once");
    if (used_.count(key) == 0) errors_->push_back(KeyPath(key) + ": unknown key");
  }
}

}  // namespace wsdf

// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reading the JSON files users write (parameter sets, calibration and diagnosis configs):
// a parse error names the line and column; every value is checked as it is taken, and an
// error names the file and the key's full path ("contacts.particle_wall.restitution") and
// what was expected; keys nobody took are refused, so a typo never passes as a default.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/common/Units.h"

namespace powdertwin {

// Reads and parses a JSON file; throws InputError with line and column on a syntax error.
nlohmann::json readJsonFile(const std::filesystem::path& file);
// Parses JSON text that came from `source` (a file name for messages).
nlohmann::json parseJsonText(const std::string& text, const std::string& source);

class JsonFields {
 public:
  // `path` is the object's own key path ("" for the top level); throws InputError when `value`
  // is not an object.
  JsonFields(const nlohmann::json& value, std::string source, std::string path = "");

  bool has(const char* key) const;
  // Each getter marks the key as read and returns `fallback` when it is absent.
  double number(const char* key, double fallback);                              // finite
  double quantity(const char* key, units::Dimension d, double fallback);        // "5 MPa"
  std::string string(const char* key, const std::string& fallback);
  bool boolean(const char* key, bool fallback);
  std::uint64_t unsignedInteger(const char* key, std::uint64_t fallback);
  // One of `choices` (exact strings); returns the index.
  int choice(const char* key, std::initializer_list<const char*> choices, int fallback);
  std::vector<std::string> strings(const char* key);
  // Values that may be anything (arrays of objects, sub-objects): the caller checks them.
  const nlohmann::json* raw(const char* key);
  // A nested object, read with its own JsonFields (nothing when absent).
  std::optional<JsonFields> object(const char* key);

  // Throws InputError naming the first key that no getter took.
  void finish() const;

  // An error about `key` of this object.
  [[noreturn]] void fail(const char* key, const std::string& expected) const;
  std::string keyPath(const char* key) const;
  const std::string& source() const { return source_; }

 private:
  const nlohmann::json* value_;
  std::string source_, path_;
  std::vector<std::string> taken_;
  const nlohmann::json* take(const char* key);
};

}  // namespace powdertwin

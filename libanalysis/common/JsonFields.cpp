// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/common/JsonFields.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "libanalysis/common/InputError.h"
#include "libanalysis/common/TextPosition.h"

namespace powdertwin {

using nlohmann::json;

json parseJsonText(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, col] = lineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1);
    std::string what = e.what();
    const auto colon = what.find(": ", what.find("parse error"));
    throw InputError(source, line, col, "not valid JSON" + (colon == std::string::npos ? "" : what.substr(colon)));
  } catch (const json::out_of_range& e) {
    // A number beyond a double ("1e999"): the library names the text but not where it stands.
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    const std::string number = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const auto at = number.empty() ? std::string::npos : text.find(number);
    const std::string problem = "not valid JSON: the number " + (number.empty() ? std::string("") : number + " ") +
                                "is out of the range of a double";
    if (at == std::string::npos) throw InputError(source, problem);
    const auto [line, col] = lineAndColumn(text, at);
    throw InputError(source, line, col, problem);
  }
}

json readJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return parseJsonText(s.str(), file.string());
}

JsonFields::JsonFields(const json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {
  if (!value.is_object())
    throw InputError(source_, (path_.empty() ? std::string("the file") : "'" + path_ + "'") +
                                  " must be a JSON object ({...})");
}

std::string JsonFields::keyPath(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

void JsonFields::fail(const char* key, const std::string& expected) const {
  throw InputError(source_, "'" + keyPath(key) + "': " + expected);
}

bool JsonFields::has(const char* key) const { return value_->contains(key); }

const json* JsonFields::take(const char* key) {
  const auto it = value_->find(key);
  if (it == value_->end()) return nullptr;
  taken_.emplace_back(key);
  return &*it;
}

double JsonFields::number(const char* key, double fallback) {
  const json* v = take(key);
  if (!v) return fallback;
  if (!v->is_number()) fail(key, "expected a number" + std::string(v->is_string() ? " without a unit" : ""));
  const double d = v->get<double>();
  if (!std::isfinite(d)) fail(key, "expected a finite number");
  return d;
}

double JsonFields::quantity(const char* key, units::Dimension d, double fallback) {
  const json* v = take(key);
  if (!v) return fallback;
  const std::string example = std::string("such as \"1.5 ") + units::siUnit(d) + "\"";
  if (v->is_number())
    fail(key, "the unit is missing: write the value with its unit, " + example + " (units: " +
                  units::acceptedUnits(d) + ")");
  if (v->is_object()) {
    // {"value": 5, "unit": "MPa"}, for scripts that keep numbers numeric.
    const auto val = v->find("value");
    const auto unit = v->find("unit");
    if (val == v->end() || unit == v->end() || !val->is_number() || !unit->is_string() || v->size() != 2)
      fail(key, "expected {\"value\": <number>, \"unit\": \"" + std::string(units::siUnit(d)) + "\"}");
    const auto f = units::unitFactor(unit->get<std::string>(), d);
    if (!f) fail(key, "unknown unit '" + unit->get<std::string>() + "' (units: " + units::acceptedUnits(d) + ")");
    const double x = val->get<double>() * *f;
    if (!std::isfinite(x)) fail(key, "expected a finite number");
    return x;
  }
  if (!v->is_string()) fail(key, "expected a value with its unit, " + example);
  const auto q = units::parseQuantity(v->get<std::string>(), d);
  if (!q)
    fail(key, "expected a number and a unit, " + example + ", not \"" + v->get<std::string>() +
                  "\" (units: " + units::acceptedUnits(d) + ")");
  return *q;
}

std::string JsonFields::string(const char* key, const std::string& fallback) {
  const json* v = take(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "expected a string");
  return v->get<std::string>();
}

bool JsonFields::boolean(const char* key, bool fallback) {
  const json* v = take(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "expected true or false");
  return v->get<bool>();
}

std::uint64_t JsonFields::unsignedInteger(const char* key, std::uint64_t fallback) {
  const json* v = take(key);
  if (!v) return fallback;
  if (!v->is_number_integer() || (v->is_number_integer() && !v->is_number_unsigned() && v->get<std::int64_t>() < 0))
    fail(key, "expected a non-negative integer");
  return v->get<std::uint64_t>();
}

int JsonFields::choice(const char* key, std::initializer_list<const char*> choices, int fallback) {
  const json* v = take(key);
  if (!v) return fallback;
  std::string list;
  for (const char* c : choices) list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
  if (!v->is_string()) fail(key, "expected one of " + list);
  int i = 0;
  for (const char* c : choices) {
    if (v->get<std::string>() == c) return i;
    ++i;
  }
  fail(key, "expected one of " + list + ", not \"" + v->get<std::string>() + "\"");
}

std::vector<std::string> JsonFields::strings(const char* key) {
  const json* v = take(key);
  std::vector<std::string> out;
  if (!v) return out;
  if (v->is_string()) return {v->get<std::string>()};
  if (!v->is_array()) fail(key, "expected a list of strings");
  for (const auto& e : *v) {
    if (!e.is_string()) fail(key, "expected a list of strings");
    out.push_back(e.get<std::string>());
  }
  return out;
}

const json* JsonFields::raw(const char* key) { return take(key); }

std::optional<JsonFields> JsonFields::object(const char* key) {
  const json* v = take(key);
  if (!v) return std::nullopt;
  if (!v->is_object()) fail(key, "expected an object ({...})");
  return JsonFields(*v, source_, keyPath(key));
}

void JsonFields::finish() const {
  for (auto it = value_->begin(); it != value_->end(); ++it)
    if (std::find(taken_.begin(), taken_.end(), it.key()) == taken_.end())
      throw InputError(source_, "unknown key '" + keyPath(it.key().c_str()) + "'");
}

}  // namespace powdertwin

#include "core/json_reader.h"

#include "core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace plenoscene {
namespace {

std::string shortDump(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

// `where` names the array in messages ("scene.json: /atmosphere/E0").
std::vector<double> readNumbers(const nlohmann::json& array, const std::string& where, std::size_t expectedCount,
                                bool nonNegative) {
  const std::string kind = nonNegative ? "non-negative finite numbers" : "finite numbers";
  const std::string expected =
      expectedCount ? fmt::format("an array of {} {}", expectedCount, kind) : fmt::format("an array of {}", kind);
  if (!array.is_array() || (expectedCount && array.size() != expectedCount) || array.empty()) {
    throw InputError(fmt::format("{}: expected {}, got {}", where, expected,
                                 array.is_array() ? fmt::format("{} elements", array.size()) : shortDump(array)));
  }
  std::vector<double> values;
  values.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    const nlohmann::json& v = array[i];
    const bool ok = v.is_number() && std::isfinite(v.get<double>()) && (!nonNegative || v.get<double>() >= 0);
    if (!ok) {
      throw InputError(fmt::format("{}/{}: expected a {} number, got {}", where, i,
                                   nonNegative ? "non-negative finite" : "finite", shortDump(v)));
    }
    values.push_back(v.get<double>());
  }
  return values;
}

}  // namespace

JsonReader::JsonReader(const nlohmann::json& object, std::string file, std::string pointer)
    : object_(object), file_(std::move(file)), pointer_(std::move(pointer)) {
  if (!object_.is_object()) {
    throw InputError(fmt::format("{}: {}: expected an object, got {}", file_, pointer_.empty() ? "/" : pointer_,
                                 shortDump(object_)));
  }
}

nlohmann::json JsonReader::parseFile(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path + ": is a directory; expected a JSON file");
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the file ({})", path, std::strerror(errno)));
  std::stringstream contents;
  contents << in.rdbuf();
  return parseText(contents.str(), path);
}

nlohmann::json JsonReader::parseText(const std::string& text, const std::string& path) {
  // nlohmann keeps the last of a key given twice in one object: a duplicate is an error.
  std::vector<std::set<std::string>> keysOfOpenObjects;
  std::vector<std::string> keyPath;  // the key being read at each depth
  std::string duplicate;
  const nlohmann::json::parser_callback_t checkKeys = [&](int depth, nlohmann::json::parse_event_t event,
                                                          nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) keysOfOpenObjects.emplace_back();
    if (event == Event::object_end) keysOfOpenObjects.pop_back();
    if (event == Event::key) {
      const std::string key = parsed.get<std::string>();
      keyPath.resize(static_cast<std::size_t>(std::max(depth - 1, 0)));  // a key of depth d is the d-th of its path
      keyPath.push_back(key);
      if (!keysOfOpenObjects.back().insert(key).second && duplicate.empty()) {
        for (const std::string& k : keyPath) duplicate += "/" + k;
      }
    }
    return true;
  };
  try {
    nlohmann::json document = nlohmann::json::parse(text, checkKeys);
    if (!duplicate.empty()) {
      throw InputError(
          fmt::format("{}: {}: the key appears twice in its object; expected each key once", path, duplicate));
    }
    return document;
  } catch (const nlohmann::json::parse_error& e) {
    // Translate the byte offset nlohmann reports into a line and column.
    const std::string& s = text;
    const std::size_t offset = std::min<std::size_t>(e.byte, s.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < offset; ++i) {
      if (s[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(fmt::format("{}:{}:{}: invalid JSON: {}", path, line, column, e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond the range of a double (1e400): the parser stops at the key it was reading.
    std::string where;
    for (const std::string& k : keyPath) where += "/" + k;
    const std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    throw InputError(fmt::format("{}: {}: {}; expected a number within ±1.8e308", path, where.empty() ? "/" : where,
                                 bracket == std::string::npos ? what : what.substr(bracket + 2)));
  }
}

void JsonReader::fail(const std::string& key, const std::string& expected) const {
  const std::string got = object_.contains(key) ? shortDump(object_.at(key)) : "nothing";
  throw InputError(fmt::format("{}: expected {}, got {}", where(key), expected, got));
}

const nlohmann::json& JsonReader::required(const std::string& key) const {
  read_.insert(key);
  if (!object_.contains(key)) throw InputError(fmt::format("{}: missing required key", where(key)));
  return object_.at(key);
}

double JsonReader::number(const std::string& key) const {
  const nlohmann::json& v = required(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "a finite number");
  return v.get<double>();
}

double JsonReader::number(const std::string& key, double fallback) const {
  read_.insert(key);
  return has(key) ? number(key) : fallback;
}

double JsonReader::numberInRange(const std::string& key, double lo, double hi) const {
  const nlohmann::json& v = required(key);
  const std::string expected = fmt::format("a number in [{}, {}]", lo, hi);
  if (!v.is_number()) fail(key, expected);
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) fail(key, expected);
  return x;
}

double JsonReader::numberInRange(const std::string& key, double lo, double hi, double fallback) const {
  read_.insert(key);
  return has(key) ? numberInRange(key, lo, hi) : fallback;
}

long JsonReader::integer(const std::string& key, long lo, long hi) const {
  const nlohmann::json& v = required(key);
  const std::string expected = fmt::format("an integer in [{}, {}]", lo, hi);
  if (!v.is_number_integer()) fail(key, expected);
  const long x = v.get<long>();
  if (x < lo || x > hi) fail(key, expected);
  return x;
}

long JsonReader::integer(const std::string& key, long lo, long hi, long fallback) const {
  read_.insert(key);
  return has(key) ? integer(key, lo, hi) : fallback;
}

bool JsonReader::boolean(const std::string& key, bool fallback) const {
  read_.insert(key);
  if (!has(key)) return fallback;
  const nlohmann::json& v = object_.at(key);
  if (!v.is_boolean()) fail(key, "true or false");
  return v.get<bool>();
}

std::string JsonReader::string(const std::string& key) const {
  const nlohmann::json& v = required(key);
  if (!v.is_string()) fail(key, "a string");
  return v.get<std::string>();
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) const {
  read_.insert(key);
  return has(key) ? string(key) : fallback;
}

std::vector<double> JsonReader::numbers(const std::string& key, std::size_t expectedCount) const {
  return readNumbers(required(key), where(key), expectedCount, false);
}

std::vector<double> JsonReader::nonNegativeNumbers(const std::string& key, std::size_t expectedCount) const {
  return readNumbers(required(key), where(key), expectedCount, true);
}

std::vector<std::vector<double>> JsonReader::rows(const std::string& key, std::size_t rowCount, std::size_t rowLength,
                                                  bool nonNegative) const {
  const nlohmann::json& v = required(key);
  if (!v.is_array() || v.size() != rowCount) fail(key, fmt::format("an array of {} rows", rowCount));
  std::vector<std::vector<double>> out;
  for (std::size_t r = 0; r < rowCount; ++r) {
    out.push_back(readNumbers(v[r], fmt::format("{}/{}", where(key), r), rowLength, nonNegative));
  }
  return out;
}

std::vector<std::vector<std::vector<double>>> JsonReader::blocks(const std::string& key, std::size_t n1, std::size_t n2,
                                                                 std::size_t n3, bool nonNegative) const {
  const nlohmann::json& v = required(key);
  if (!v.is_array() || v.size() != n1) fail(key, fmt::format("an array of {} arrays of {} rows", n1, n2));
  std::vector<std::vector<std::vector<double>>> out(n1);
  for (std::size_t i = 0; i < n1; ++i) {
    const std::string here = fmt::format("{}/{}", where(key), i);
    if (!v[i].is_array() || v[i].size() != n2) {
      throw InputError(fmt::format("{}: expected an array of {} rows, got {}", here, n2, shortDump(v[i])));
    }
    for (std::size_t j = 0; j < n2; ++j) {
      out[i].push_back(readNumbers(v[i][j], fmt::format("{}/{}", here, j), n3, nonNegative));
    }
  }
  return out;
}

JsonReader JsonReader::object(const std::string& key) const {
  return JsonReader(required(key), file_, pointer_ + "/" + key);
}

std::vector<JsonReader> JsonReader::objects(const std::string& key) const {
  const nlohmann::json& v = required(key);
  if (!v.is_array()) fail(key, "an array of objects");
  std::vector<JsonReader> readers;
  for (std::size_t i = 0; i < v.size(); ++i)
    readers.emplace_back(v[i], file_, fmt::format("{}/{}/{}", pointer_, key, i));
  return readers;
}

std::vector<std::string> JsonReader::keys() const {
  std::vector<std::string> k;
  for (const auto& item : object_.items()) k.push_back(item.key());
  return k;
}

void JsonReader::finish() const {
  for (const auto& item : object_.items()) {
    if (read_.count(item.key())) continue;
    std::string known;
    for (const std::string& k : read_) known += (known.empty() ? "" : ", ") + k;
    throw InputError(fmt::format("{}: unknown key (expected one of: {})", where(item.key()), known));
  }
}

}  // namespace plenoscene

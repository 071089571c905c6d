// Reads one JSON object of an input file strictly: every key is typed and checked, and
// keys left unread are errors. Messages name the file, the JSON pointer of the key, what
// was expected and what was found, e.g.
//   scene.json: /sun/zenith_deg: expected a number in [0, 180], got 200
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

namespace plenoscene {

class JsonReader {
 public:
  // `file`: the input file's path as the user gave it; `pointer`: this object's JSON pointer.
  JsonReader(const nlohmann::json& object, std::string file, std::string pointer = "");

  static nlohmann::json parseFile(const std::string& path);  // syntax errors name the line
  static nlohmann::json parseText(const std::string& text, const std::string& path);  // the same, from memory

  // Asking for a key makes it a known key of this object, present or not.
  bool has(const std::string& key) const {
    read_.insert(key);
    return object_.contains(key);
  }
  bool isObject(const std::string& key) const { return has(key) && object_.at(key).is_object(); }
  bool isNumber(const std::string& key) const { return has(key) && object_.at(key).is_number(); }
  bool isString(const std::string& key) const { return has(key) && object_.at(key).is_string(); }

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double numberInRange(const std::string& key, double lo, double hi) const;
  double numberInRange(const std::string& key, double lo, double hi, double fallback) const;
  long integer(const std::string& key, long lo, long hi) const;
  long integer(const std::string& key, long lo, long hi, long fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::vector<double> numbers(const std::string& key, std::size_t expectedCount = 0) const;
  std::vector<double> nonNegativeNumbers(const std::string& key, std::size_t expectedCount = 0) const;
  // Nested arrays: rowCount rows of rowLength numbers each.
  std::vector<std::vector<double>> rows(const std::string& key, std::size_t rowCount, std::size_t rowLength,
                                        bool nonNegative) const;
  // Three nesting levels: n1 blocks of n2 rows of n3 numbers.
  std::vector<std::vector<std::vector<double>>> blocks(const std::string& key, std::size_t n1, std::size_t n2,
                                                       std::size_t n3, bool nonNegative) const;

  const nlohmann::json& raw(const std::string& key) const { return required(key); }  // for shapes of its own

  JsonReader object(const std::string& key) const;
  std::vector<JsonReader> objects(const std::string& key) const;  // an array of objects
  std::vector<std::string> keys() const;                          // for maps such as materials

  // Throws if the object holds a key that none of the calls above asked for.
  void finish() const;

  std::string where(const std::string& key) const { return file_ + ": " + pointer_ + "/" + key; }
  std::string whereSelf() const { return file_ + ": " + (pointer_.empty() ? "/" : pointer_); }
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

 private:
  const nlohmann::json& required(const std::string& key) const;

  const nlohmann::json& object_;
  std::string file_;
  std::string pointer_;
  mutable std::set<std::string> read_;
};

}  // namespace plenoscene

// A family of models chosen by name in an input (BRF models, atmosphere models, camera
// models, ...): each entry maps a name to a one-line description and a value, usually the
// function that reads the model's JSON object. Each family builds its registry on first
// use in one function that lists its entries (e.g. brfModels() in reflectance/brf_models.cpp),
// so no entry depends on static initialisation. An unknown name is an InputError that
// names the input (file and JSON pointer), the name and every registered name with its
// description, e.g.
//   scene.json: /materials/x/model: expected "lambertian", "rpv", "ross_li" or "tabulated", got "phong"
//     BRF models:
//       lambertian  the same reflectance toward every direction
//       ...
// A registry is immutable once built and shared read-only by every thread.
#pragma once

#include "core/error.h"
#include "core/json_reader.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace plenoscene {

namespace registry_detail {

// `"a", "b" or "c"`.
std::string quotedAlternatives(const std::vector<std::string>& names);

// The InputError message for `name` (quoted as JSON) at `where`.
std::string unknownNameMessage(const std::string& where, const std::string& name, const std::string& family,
                               const std::vector<std::pair<std::string, std::string>>& namesAndDocs);

// Throws std::logic_error for an empty or repeated name or a description that is empty or
// longer than one line.
void checkNewEntry(const std::string& family, const std::vector<std::string>& names, const std::string& name,
                   const std::string& doc);

}  // namespace registry_detail

template <class T>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string doc;  // one line
    T value;
  };

  // `family`: the plural name in messages ("BRF models"); `usage`: where the names are
  // given ("scene file: /materials/<name>/model"), for listings.
  Registry(std::string family, std::string usage) : family_(std::move(family)), usage_(std::move(usage)) {}

  // Registration of a name already registered is a programming error: std::logic_error.
  Registry& add(std::string name, std::string doc, T value) {
    registry_detail::checkNewEntry(family_, names(), name, doc);
    entries_.push_back({std::move(name), std::move(doc), std::move(value)});
    return *this;
  }

  const T* find(const std::string& name) const {
    for (const Entry& e : entries_) {
      if (e.name == name) return &e.value;
    }
    return nullptr;
  }

  // `where` names the input in the message ("scene.json: /materials/x/model").
  const T& get(const std::string& name, const std::string& where) const {
    if (const T* value = find(name)) return *value;
    throw InputError(registry_detail::unknownNameMessage(where, name, family_, namesAndDocs()));
  }

  // The entry named by the string at `key` of `object` (required).
  const T& get(const JsonReader& object, const std::string& key) const {
    return get(object.string(key), object.where(key));
  }

  // The same, `fallback` when the key is absent.
  const T& get(const JsonReader& object, const std::string& key, const std::string& fallback) const {
    return get(object.string(key, fallback), object.where(key));
  }

  // The name of the first entry whose value equals `value` (for values such as enums).
  const std::string& nameOf(const T& value) const {
    for (const Entry& e : entries_) {
      if (e.value == value) return e.name;
    }
    throw std::logic_error(family_ + ": a value with no registered name");
  }

  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const Entry& e : entries_) n.push_back(e.name);
    return n;
  }
  // `"a", "b" or "c"`, in registration order.
  std::string alternatives() const { return registry_detail::quotedAlternatives(names()); }
  const std::string& family() const { return family_; }
  const std::string& usage() const { return usage_; }

 private:
  std::vector<std::pair<std::string, std::string>> namesAndDocs() const {
    std::vector<std::pair<std::string, std::string>> n;
    for (const Entry& e : entries_) n.emplace_back(e.name, e.doc);
    return n;
  }

  std::string family_;
  std::string usage_;
  std::vector<Entry> entries_;
};

}  // namespace plenoscene

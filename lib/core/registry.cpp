#include "core/registry.h"

#include <fmt/format.h>

#include <algorithm>

namespace plenoscene::registry_detail {

std::string quotedAlternatives(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += nlohmann::json(names[i]).dump();
  }
  return text;
}

std::string unknownNameMessage(const std::string& where, const std::string& name, const std::string& family,
                               const std::vector<std::pair<std::string, std::string>>& namesAndDocs) {
  std::vector<std::string> names;
  std::size_t width = 0;
  for (const auto& [n, doc] : namesAndDocs) {
    names.push_back(n);
    width = std::max(width, n.size());
  }
  std::string got = nlohmann::json(name).dump();
  if (got.size() > 60) got = got.substr(0, 57) + "...";  // as JsonReader quotes values
  std::string message = fmt::format("{}: expected {}, got {}\n  {}:", where, quotedAlternatives(names), got, family);
  for (const auto& [n, doc] : namesAndDocs) message += fmt::format("\n    {:<{}}  {}", n, width, doc);
  return message;
}

void checkNewEntry(const std::string& family, const std::vector<std::string>& names, const std::string& name,
                   const std::string& doc) {
  if (name.empty()) throw std::logic_error(family + ": an entry with an empty name");
  if (std::find(names.begin(), names.end(), name) != names.end()) {
    throw std::logic_error(fmt::format("{}: \"{}\" is registered twice", family, name));
  }
  if (doc.empty() || doc.find('\n') != std::string::npos) {
    throw std::logic_error(fmt::format("{}: \"{}\" needs a one-line description", family, name));
  }
}

}  // namespace plenoscene::registry_detail

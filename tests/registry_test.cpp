// The registries of named models (core/registry.h): lookup, the message for an unknown
// name, rejected registrations, and every family's names against the names the documents
// give (docs/scene-format.md, docs/query.md), read from the documents themselves.
#include "atmosphere/atmosphere_models.h"
#include "core/error.h"
#include "core/quadrature_rules.h"
#include "core/registry.h"
#include "input_error_message.h"
#include "io/image_writers.h"
#include "lightfield/lobe_bases.h"
#include "query/camera_models.h"
#include "reflectance/brf_models.h"
#include "scene/background_estimators.h"
#include "scene/geometry_types.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

using namespace plenoscene;
using namespace plenoscene::test;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

Registry<int> colours() {
  Registry<int> r("colours", "test file: /colour");
  r.add("red", "the long wavelengths", 1).add("green", "the middle", 2).add("blue", "the short wavelengths", 3);
  return r;
}

std::string textOf(const std::string& file) {
  std::ifstream in(std::string(PLENOSCENE_DOCS) + "/" + file);
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The lines of `file` (under docs/) from the heading that starts with `heading` to the next
// heading of the same level.
std::vector<std::string> sectionOf(const std::string& file, const std::string& heading) {
  std::ifstream in(std::string(PLENOSCENE_DOCS) + "/" + file);
  REQUIRE(in);
  std::vector<std::string> lines;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      if (inside) break;
      inside = line.rfind(heading, 0) == 0;
      continue;
    }
    if (inside) lines.push_back(line);
  }
  REQUIRE(!lines.empty());
  return lines;
}

// The cells of a markdown table row.
std::vector<std::string> cellsOf(const std::string& row) {
  std::vector<std::string> cells;
  std::stringstream ss(row.substr(1));
  std::string cell;
  while (std::getline(ss, cell, '|')) cells.push_back(cell);
  return cells;
}

// Every match of the first group of `pattern` in `text`.
std::set<std::string> matches(const std::string& text, const std::string& pattern) {
  std::set<std::string> found;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    found.insert((*it)[1].str());
  }
  return found;
}

// The names quoted as `"name"` in the last cell of the table row of key `key`.
std::set<std::string> namesInRow(const std::vector<std::string>& section, const std::string& key) {
  for (const std::string& line : section) {
    if (line.rfind("| `" + key + "` |", 0) == 0) return matches(cellsOf(line).back(), "`\"([a-z_0-9]+)\"`");
  }
  FAIL("no table row for " << key);
  return {};
}

template <class T>
std::set<std::string> namesOf(const Registry<T>& registry) {
  const std::vector<std::string> names = registry.names();
  return {names.begin(), names.end()};
}

}  // namespace

TEST_CASE("registry: entries by name in registration order", "[registry]") {
  const Registry<int> r = colours();
  CHECK(r.names() == std::vector<std::string>{"red", "green", "blue"});
  CHECK(r.get("green", "here") == 2);
  CHECK(*r.find("blue") == 3);
  CHECK(r.find("violet") == nullptr);
  CHECK(r.nameOf(3) == "blue");
  CHECK(r.alternatives() == "\"red\", \"green\" or \"blue\"");
  CHECK(r.family() == "colours");
  CHECK(r.usage() == "test file: /colour");
}

TEST_CASE("registry: an unknown name names the input and lists the registered names with their descriptions",
          "[registry]") {
  const Registry<int> r = colours();
  CHECK(inputErrorOf([&] { r.get("violet", "test.json: /colour"); }) ==
        "test.json: /colour: expected \"red\", \"green\" or \"blue\", got \"violet\"\n"
        "  colours:\n"
        "    red    the long wavelengths\n"
        "    green  the middle\n"
        "    blue   the short wavelengths");
  // From a JSON object: the key's pointer, with or without a fallback.
  const json object = {{"colour", "violet"}};
  const JsonReader reader(object, "test.json", "/paint");
  CHECK_THROWS_WITH(r.get(reader, "colour"),
                    Contains("test.json: /paint/colour: expected \"red\"") && Contains("got \"violet\""));
  const json empty = json::object();
  CHECK(r.get(JsonReader(empty, "test.json"), "colour", "blue") == 3);
  // A value of the wrong type is the reader's own message.
  const json number = {{"colour", 7}};
  CHECK_THROWS_WITH(r.get(JsonReader(number, "test.json"), "colour"), Contains("/colour: expected a string, got 7"));
}

TEST_CASE("registry: a name registered twice, an empty name or a description of more than one line is rejected",
          "[registry]") {
  Registry<int> r = colours();
  CHECK_THROWS_AS(r.add("green", "again", 4), std::logic_error);
  CHECK_THROWS_WITH(r.add("green", "again", 4), Contains("colours") && Contains("\"green\" is registered twice"));
  CHECK_THROWS_AS(r.add("", "no name", 5), std::logic_error);
  CHECK_THROWS_AS(r.add("cyan", "", 6), std::logic_error);
  CHECK_THROWS_AS(r.add("cyan", "two\nlines", 6), std::logic_error);
  CHECK(r.names().size() == 3);
}

TEST_CASE("registry: every family's names are the documented ones", "[registry]") {
  // docs/scene-format.md §5, the `model` row of the materials table.
  CHECK(namesOf(brfModels()) == namesInRow(sectionOf("scene-format.md", "## 5. `materials`"), "model"));
  // docs/scene-format.md §7: "`model` is `"clear_sky"` (built in, §7b) or `"table"`".
  std::set<std::string> atmospheres;
  for (const std::string& line : sectionOf("scene-format.md", "## 7. `atmosphere`")) {
    if (line.rfind("`model` is ", 0) == 0) atmospheres = matches(line, "`\"([a-z_0-9]+)\"`");
  }
  CHECK(namesOf(atmosphereModels()) == atmospheres);
  // docs/scene-format.md §8, the `rule` row; §8b, the `estimator` row.
  CHECK(namesOf(skyRules()) == namesInRow(sectionOf("scene-format.md", "## 8. `accuracy.sky`"), "rule"));
  CHECK(namesOf(backgroundEstimators()) ==
        namesInRow(sectionOf("scene-format.md", "## 8b. `accuracy.background`"), "estimator"));
  // docs/scene-format.md §9, the first column of the table of types.
  std::set<std::string> geometry;
  bool inTable = false;
  for (const std::string& line : sectionOf("scene-format.md", "## 9. `geometry`")) {
    if (line.rfind("| type |", 0) == 0) inTable = true;
    else if (inTable && line.rfind("|", 0) != 0) break;
    else if (inTable) {
      for (const std::string& name : matches(cellsOf(line).front(), "`([a-z_0-9]+)`")) geometry.insert(name);
    }
  }
  CHECK(namesOf(geometryTypes()) == geometry);
  // docs/scene-format.md §11, the `basis` row of the store table.
  CHECK(namesOf(lobeBases()) == namesInRow(sectionOf("scene-format.md", "## 11. `output`"), "basis"));
  // docs/query.md "Cameras": each model's {"model": "..."} object.
  std::string cameras;
  for (const std::string& line : sectionOf("query.md", "## Cameras")) cameras += line + "\n";
  CHECK(namesOf(cameraModels()) == matches(cameras, "\\{\"model\": \"([a-z_]+)\""));
  // docs/query.md, the options table: --exr, --envi, --geotiff and --png are the image
  // outputs (docs/image-formats.md); each is documented as an option.
  CHECK(namesOf(imageWriters()) == std::set<std::string>{"exr", "envi", "geotiff", "png"});
  const std::string options = textOf("query.md");
  for (const std::string& name : imageWriters().names()) CHECK_THAT(options, Contains("`--" + name + " FILE"));
}

TEST_CASE("registry: every family lists its names when asked for one it does not have", "[registry]") {
  const auto check = [](const auto& registry) {
    const std::string message = inputErrorOf([&] { registry.get("no_such_model", "input.json: /key"); });
    CHECK_THAT(message, Contains("input.json: /key: expected ") && Contains("got \"no_such_model\"") &&
                            Contains(registry.family() + ":"));
    for (const auto& e : registry.entries()) CHECK_THAT(message, Contains("\"" + e.name + "\"") && Contains(e.doc));
  };
  check(brfModels());
  check(atmosphereModels());
  check(geometryTypes());
  check(quadratureRules());
  check(skyRules());
  check(backgroundEstimators());
  check(cameraModels());
  check(imageWriters());
  check(lobeBases());
}

TEST_CASE("registry: the sky rules' names are those of nameOf", "[registry]") {
  for (const auto& e : quadratureRules().entries()) {
    CHECK(nameOf(e.value) == e.name);
    CHECK(quadratureRuleFromName(e.name) == e.value);
  }
}

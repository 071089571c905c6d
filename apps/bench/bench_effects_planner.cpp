// Benchmark of the effects planner: what it saves on the default scene and on the same
// ground without the sphere, against every effect forced on, measured side by side (runs
// alternate, medians of 7): rays traced per stage, seconds per stage and for all of
// formulas (1)-(12), and the largest difference of E_in between the two. Not a test:
// numbers depend on the machine; compare the ratios.
#include "core/freed_memory_reuse.h"
#include "core/json_reader.h"
#include "simulate/simulation.h"
#include "trace/ray_tracer.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <vector>

using namespace plenoscene;

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Measured {
  std::map<std::string, std::vector<double>> seconds;  // per stage, one per run
  std::map<std::string, std::uint64_t> rays;           // per stage
  std::vector<double> total;                           // formulas (1)-(12), planner included
  SpectralField E_in;
};

void measureOnce(const Scene& scene, const RayTracer& tracer, Measured& m) {
  const auto start = Clock::now();
  IrradianceResult r = computeIrradiance(scene, tracer, false);
  m.total.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  for (const StageStats& s : r.stages) {
    m.seconds[s.name].push_back(s.seconds);
    m.rays[s.name] = s.rays;
  }
  m.E_in = std::move(r.E_in);
}

double largestRelativeDifference(const SpectralField& a, const SpectralField& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    if (b.values[i] > 0) d = std::max(d, std::abs(double(a.values[i]) - b.values[i]) / b.values[i]);
  }
  return d;
}

void compare(const std::string& title, nlohmann::json document, int repeats) {
  nlohmann::json forcedOn = document;
  for (const char* e : {"shadows", "sky_view", "background", "sky_via_background"}) forcedOn["effects"][e] = "on";
  const Scene automatic = sceneFromJson(document, title, PLENOSCENE_ASSETS_DIR);
  const Scene everything = sceneFromJson(forcedOn, title, PLENOSCENE_ASSETS_DIR);
  const RayTracer tracer(automatic.mesh, automatic.facets);
  Measured a, on;
  for (int i = 0; i < repeats; ++i) {  // alternate, so that both see the same load
    measureOnce(automatic, tracer, a);
    measureOnce(everything, tracer, on);
  }
  fmt::print("\n{}: {} facets; median of {} alternating runs\n\n", title, automatic.facets.size(), repeats);
  fmt::print("| {:<34} | {:>12} | {:>12} | {:>10} | {:>10} | {:>8} |\n", "stage", "rays, on", "rays, auto", "s, on",
             "s, auto", "s ratio");
  fmt::print("|{:-<36}|{:->14}|{:->14}|{:->12}|{:->12}|{:->10}|\n", "", "", "", "", "", "");
  std::vector<std::string> names;
  for (const auto& [name, ignored] : on.seconds) names.push_back(name);
  for (const auto& [name, ignored] : a.seconds) {
    if (!on.seconds.count(name)) names.push_back(name);
  }
  for (const std::string& name : names) {
    const double sOn = on.seconds.count(name) ? median(on.seconds[name]) : 0;
    const double sAuto = a.seconds.count(name) ? median(a.seconds[name]) : 0;
    fmt::print("| {:<34} | {:>12} | {:>12} | {:>10.4f} | {:>10.4f} | {:>8.3f} |\n", name, on.rays[name], a.rays[name],
               sOn, sAuto, sOn > 0 ? sAuto / sOn : 0.0);
  }
  const double tOn = median(on.total), tAuto = median(a.total);
  fmt::print("| {:<34} | {:>12} | {:>12} | {:>10.4f} | {:>10.4f} | {:>8.3f} |\n", "formulas (1)-(12), all stages", "",
             "", tOn, tAuto, tAuto / tOn);
  fmt::print("\nlargest relative difference of E_in, auto against on: {:.3g}\n",
             largestRelativeDifference(a.E_in, on.E_in));
}

}  // namespace

int main() {
  plenoscene::keepFreedMemoryForReuse();
  const std::string path = std::string(PLENOSCENE_ASSETS_DIR) + "/scenes/sphere-over-ground/scene.json";
  nlohmann::json document = JsonReader::parseFile(path);
  document["output"] = {{"previews", {{"enabled", false}}}};
  const int repeats = 7;
  compare("default scene (sphere-over-ground)", document, repeats);
  document["geometry"] = nlohmann::json::array({document["geometry"][0]});
  compare("flat ground (the default scene without its sphere)", document, repeats);
  return 0;
}

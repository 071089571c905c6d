// The pipeline (simulate/pipeline.h): which stages a product needs, stage outputs equal to
// the stage functions called directly, work ranges that split the facets giving the rows
// of one range over all facets, and the invariant checks' NumericalError messages.
#include "core/error.h"
#include "irradiance/exact_transport.h"
#include "irradiance/gathering_transport.h"
#include "scene_fixtures.h"
#include "simulate/invariants.h"
#include "simulate/pipeline.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

using namespace plenoscene;
using namespace plenoscene::test;

namespace {

// A box standing on the ground under an oblique sun: shadows, partial sky view and
// inter-reflections, gathered with a fixed seed.
json shadedScene() {
  json d = baseScene();
  d["sun"] = {{"zenith_deg", 40}, {"azimuth_deg", 30}};
  d["geometry"] = {rectangle(10, 10, 400), rectangle(2, 3, 24, {0, 0, 1.5}, {90, 0, 0}),
                   rectangle(2, 3, 24, {0, 1, 1.5}, {90, 0, 0})};
  d["accuracy"]["background"] = {{"estimator", "gathering"}, {"rays", 64}, {"seed", 3}};
  d["output"]["view_directions_deg"] = {{0, 0}, {30, 120}};
  return d;
}

std::vector<std::string> namesOf(const std::vector<const Stage*>& stages) {
  std::vector<std::string> names;
  for (const Stage* s : stages) names.push_back(s->name());
  return names;
}

bool sameRows(const SpectralField& a, const SpectralField& b, WorkRange rows) {
  const std::size_t C = a.channels();
  return std::equal(a.values.begin() + rows.begin * C, a.values.begin() + rows.end * C,
                    b.values.begin() + rows.begin * C);
}

}  // namespace

TEST_CASE("The pipeline runs only the stages a product needs, in order", "[pipeline]") {
  const Scene scene = makeScene(shadedScene());
  const Pipeline pipeline = Pipeline::standard();
  RunState run(scene, false);
  // From the stages' declared inputs: E_dir needs the tracer and the plan, nothing else.
  CHECK(namesOf(pipeline.stagesFor({Product::DirectIrradiance}, run)) ==
        std::vector<std::string>{"build Embree scene", "effects planner", "direct"});
  CHECK(namesOf(pipeline.stagesFor({Product::LobeError}, run)).size() == 8);  // all but incident, L_o
  pipeline.run(run, {Product::DirectIrradiance});
  REQUIRE(run.stages.size() == 3);
  CHECK(run.stages[2].name == "direct");
  CHECK(run.stages[2].cpuSeconds >= 0);
  // What the run holds is not made again.
  CHECK(namesOf(pipeline.stagesFor({Product::SkyIrradiance}, run)) == std::vector<std::string>{"sky"});
}

TEST_CASE("Two stages that make one product are rejected", "[pipeline]") {
  Pipeline pipeline = Pipeline::standard();
  struct SecondDirect final : Stage {
    std::string name() const override { return "second direct"; }
    std::vector<Product> inputs() const override { return {}; }
    std::vector<Product> outputs() const override { return {Product::DirectIrradiance}; }
    std::vector<StageStats> run(RunState&) const override { return {}; }
  };
  CHECK_THROWS_WITH(pipeline.add(std::make_unique<SecondDirect>()),
                    Catch::Contains("'direct' and 'second direct' both make E_dir"));
}

TEST_CASE("Pipeline stages give what the stage functions give when called directly", "[pipeline]") {
  // Reference: the direct and sky functions with every ray traced (no planner filter): the
  // planner leaves out only rays whose answer it knows, so the fields are equal. The
  // functions trace one shadow ray per facet, so the scene asks for that.
  json d = shadedScene();
  d["accuracy"]["shadow_edges"] = "centroid";
  const Scene scene = makeScene(d);
  RunState run(scene, false);
  Pipeline::standard().run(run, {Product::IncidentIrradiance});
  const Irradiance direct = computeIrradiance(scene);
  CHECK(run.E_dir.values == direct.E_dir.values);
  CHECK(run.E_sky.values == direct.E_sky.values);
  // (1), summed as floats in the order E_dir + E_sky + E_bkg.
  for (std::size_t i = 0; i < run.E_in.values.size(); ++i) {
    REQUIRE(run.E_in.values[i] == run.E_dir.values[i] + run.E_sky.values[i] + run.background.E_bkg.values[i]);
  }
  CHECK(!run.effects.empty());
}

TEST_CASE("Stages over ranges that split the facets give the rows of one run over all facets", "[pipeline]") {
  // Reference: the same stages over every facet in one range.
  const Scene scene = makeScene(shadedScene());
  const Pipeline pipeline = Pipeline::standard();
  RunState whole(scene, false);
  pipeline.run(whole, {Product::ViewRadiance});
  const std::size_t n = scene.facets.size(), half = n / 2 + 7;
  for (const WorkRange range : {WorkRange{0, half}, WorkRange{half, n}}) {
    RunState part(scene, false);
    part.facets = range;
    pipeline.run(part, {Product::SkyIrradiance, Product::DirectIrradiance});
    CHECK(sameRows(part.E_dir, whole.E_dir, range));
    CHECK(sameRows(part.E_sky, whole.E_sky, range));
    for (std::size_t f = range.begin; f < range.end; ++f) {
      for (std::size_t k = 0; k < whole.quadrature.size(); ++k) {
        REQUIRE(part.skyVisibility.visible(f, k) == whole.skyVisibility.visible(f, k));
      }
    }
    // L_o over the range from the whole run's incident light.
    std::vector<SpectralField> L_o = outgoingRadianceFieldsFor(scene, scene.viewDirections_rad);
    computeOutgoingRadiance(*whole.radiance, scene.viewDirections_rad, range, L_o);
    for (std::size_t d = 0; d < L_o.size(); ++d) CHECK(sameRows(L_o[d], whole.L_o[d], range));
  }
}

TEST_CASE("Transport rows over ranges join to the rows of all facets", "[pipeline]") {
  const Scene scene = makeScene(shadedScene());
  const RayTracer tracer(scene.mesh, scene.facets);
  const std::size_t n = scene.facets.size(), half = n / 3;
  StageStats ignored;
  SECTION("gathering: each row depends on its facet and the seed only") {
    const TransportMatrix all = buildGatheringTransport(scene, tracer, 32, 9, ignored, false);
    for (const WorkRange range : {WorkRange{0, half}, WorkRange{half, n}}) {
      const TransportMatrix part = buildGatheringTransport(scene, tracer, 32, 9, ignored, false, nullptr, range);
      for (std::size_t t = 0; t < n; ++t) {
        const auto rowOf = [t](const TransportMatrix& m) {
          return std::vector<std::uint32_t>(m.source.begin() + m.rowStart[t], m.source.begin() + m.rowStart[t + 1]);
        };
        if (range.contains(t)) {
          REQUIRE(rowOf(part) == rowOf(all));
        } else {
          REQUIRE(rowOf(part).empty());
        }
      }
    }
  }
  SECTION("exact pair sum: the entries of two pair ranges are the entries of all pairs") {
    using Entry = std::tuple<std::size_t, std::uint32_t, float>;
    const auto entriesOf = [&](const TransportMatrix& m, std::vector<Entry>& out) {
      for (std::size_t t = 0; t < n; ++t) {
        for (std::uint64_t e = m.rowStart[t]; e < m.rowStart[t + 1]; ++e)
          out.emplace_back(t, m.source[e], m.entryWeight[e]);
      }
    };
    std::vector<Entry> all, joined;
    entriesOf(buildExactTransport(scene, tracer, 3, ignored, false), all);
    entriesOf(buildExactTransport(scene, tracer, 3, ignored, false, {0, half}), joined);
    entriesOf(buildExactTransport(scene, tracer, 3, ignored, false, {half, n}), joined);
    std::sort(all.begin(), all.end());
    std::sort(joined.begin(), joined.end());
    CHECK(!all.empty());
    CHECK(joined == all);
  }
}

TEST_CASE("Invariant checks name the stage, field, facet, wavelength and value", "[pipeline]") {
  const SpectralGrid grid = makeScene(shadedScene()).grid;
  SpectralField E("E_sky", "W m-2 nm-1", grid, 10);
  CHECK_NOTHROW(requireFiniteNonNegative("sky", E, WorkRange::all(10)));
  E.values[7 * 2 + 1] = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_MATCHES(requireFiniteNonNegative("sky", E, WorkRange::all(10)), NumericalError,
                       Catch::Matchers::Message(
                           "stage 'sky': E_sky of facet 7 at 650nm is nan (W m-2 nm-1, expected a finite value >= 0)"));
  CHECK_NOTHROW(requireFiniteNonNegative("sky", E, {0, 7}));  // facet 7 lies outside the range
  E.values[7 * 2 + 1] = 0;
  E.values[3 * 2] = -1e-3f;
  CHECK_THROWS_WITH(requireFiniteNonNegative("sky", E, WorkRange::all(10)),
                    Catch::Contains("facet 3 at 450nm is -0.001"));

  SpectralField E_bkg("E_bkg", "W m-2 nm-1", grid, 10), stderrOf("E_bkg_stderr", "W m-2 nm-1", grid, 10);
  EffectBound bound;
  bound.include(0.5, 1.0);
  E_bkg.values[4 * 2] = 0.5004f;  // within the 1e-3 margin
  CHECK_NOTHROW(requireWithinBound("background", E_bkg, stderrOf, bound, 6, WorkRange::all(10)));
  E_bkg.values[4 * 2] = 0.6f;
  CHECK_THROWS_WITH(requireWithinBound("background", E_bkg, stderrOf, bound, 6, WorkRange::all(10)),
                    Catch::Contains("E_bkg of facet 4 at 450nm is 0.6"));
  stderrOf.values[4 * 2] = 0.02f;  // six standard errors cover it
  CHECK_NOTHROW(requireWithinBound("background", E_bkg, stderrOf, bound, 6, WorkRange::all(10)));
  bound.rigorous = false;  // a sampled bound is not checked
  stderrOf.values[4 * 2] = 0;
  CHECK_NOTHROW(requireWithinBound("background", E_bkg, stderrOf, bound, 6, WorkRange::all(10)));
}

TEST_CASE("Stages that estimate their error report it", "[pipeline]") {
  json d = shadedScene();
  d["output"]["store"] = {{"enabled", true}, {"voxel_size_m", 1.0}};
  const Scene scene = makeScene(d);
  RunState run(scene, false);
  Pipeline::standard().run(run, {Product::LobeError});
  const auto lobeError = std::find_if(run.stages.begin(), run.stages.end(),
                                      [](const StageStats& s) { return s.name == "store lobe error"; });
  REQUIRE(lobeError != run.stages.end());
  CHECK(lobeError->errorEstimate == run.lobeError.rms);
  CHECK(std::isfinite(lobeError->errorEstimate));
}

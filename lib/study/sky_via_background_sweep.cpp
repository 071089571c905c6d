#include "study/sky_via_background_sweep.h"

#include "study/sweep_rows.h"

#include <fmt/format.h>

#include <algorithm>

namespace plenoscene {

SkyViaBackgroundSweep runSkyViaBackgroundSweep(const StudyContext& context, const BackgroundReference& reference,
                                               const OneBounce& referenceBounce,
                                               const BackgroundReference& sceneGathering) {
  const Scene& scene = context.scene;
  const std::size_t c = context.channel;
  const IrradianceResult& light = context.baseline;
  SkyViaBackgroundSweep sweep;
  sweep.probes = context.probes;
  sweep.channelLabel = scene.grid.label(c);

  // Bounce 1's sun part does not depend on the sky part: "off" is "on" without it.
  const auto compare = [&](const BackgroundReference& m, const OneBounce& on, const OneBounce* timedOff) {
    SkyViaBackgroundRow withSky{m.method, true, {}, {}, {}, -1, -1};
    SkyViaBackgroundRow without{m.method, false, {}, {}, {}, -1, -1};
    if (timedOff) {
      withSky.bounceSeconds = on.seconds, withSky.stageSeconds = m.buildSeconds + on.seconds;
      without.bounceSeconds = timedOff->seconds, without.stageSeconds = m.buildSeconds + timedOff->seconds;
    }
    for (const Probe& p : context.probes) {
      const double total = on.total.at(p.facet, c), sky = on.sky.at(p.facet, c), sunOnly = on.sun.at(p.facet, c);
      withSky.value.push_back(total);
      withSky.skyShare.push_back(total > 0 ? sky / total : 0.0);
      withSky.error.push_back(0);
      without.value.push_back(sunOnly);
      without.skyShare.push_back(0);
      without.error.push_back(errorAgainstReference(sunOnly, total, 0));
    }
    sweep.rows.push_back(withSky);
    sweep.rows.push_back(without);
    for (std::size_t material = 0; material < scene.materials.size(); ++material) {
      double sky = 0, total = 0;
      for (std::size_t f = 0; f < scene.facets.size(); ++f) {
        if (scene.facets.material[f] != material) continue;
        sky += scene.facets.area_m2[f] * on.sky.at(f, c);
        total += scene.facets.area_m2[f] * on.total.at(f, c);
      }
      sweep.materials.push_back({m.method, scene.materials[material].name, total > 0 ? sky / total : 0.0});
    }
  };
  compare(reference, referenceBounce, nullptr);
  // Timed side by side, three times each, the fastest kept: the bounces take milliseconds.
  OneBounce on = bounceOnce(scene, sceneGathering.matrix, light.E_dir, &light.E_sky);
  OneBounce off = bounceOnce(scene, sceneGathering.matrix, light.E_dir, nullptr);
  for (int repeat = 0; repeat < 2; ++repeat) {
    on.seconds = std::min(on.seconds, bounceOnce(scene, sceneGathering.matrix, light.E_dir, &light.E_sky).seconds);
    off.seconds = std::min(off.seconds, bounceOnce(scene, sceneGathering.matrix, light.E_dir, nullptr).seconds);
  }
  compare(sceneGathering, on, &off);
  return sweep;
}

StudySection SkyViaBackgroundSweep::section() const {
  using T = StudyTable;
  StudySection section;
  section.title = "Sky via background";
  SweepTables tables(
      csvHeadersPerProbe({"estimator", "sky_via_background"}, probes,
                         {"_E_bkg_W_m-2_nm-1", "_sky_share", "_relative_error"},
                         {"bounce_seconds", "stage_seconds", "bounce_time_ratio_on_off", "stage_time_ratio_on_off"}),
      shownHeadersPerProbe({"estimator", "sky via background"}, probes, "E_bkg ", " (sky share, or error)",
                           {"bounce (s)", "stage (s)", "time on / off: bounce, stage"}));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const SkyViaBackgroundRow& r = rows[k];
    const SkyViaBackgroundRow& on = rows[k - k % 2];
    const SkyViaBackgroundRow& off = rows[k - k % 2 + 1];
    const bool timed = r.bounceSeconds >= 0;
    const double bounceRatio = timed ? on.bounceSeconds / off.bounceSeconds : 0;
    const double stageRatio = timed ? on.stageSeconds / off.stageSeconds : 0;
    const auto timing = [&](double value, const char* format) {
      return timed ? T::number(value, format) : T::text("");
    };
    std::vector<T::Cell> full{T::text(r.estimator), T::text(r.skyViaBackground ? "on" : "off")};
    std::vector<T::Cell> brief = full;
    for (std::size_t i = 0; i < probes.size(); ++i) {
      full.insert(full.end(), {T::number(r.value[i], "{:.5g}"), T::number(r.skyShare[i], "{:.4f}"),
                               T::number(r.error[i], "{:+.2e}")});
      brief.push_back(T::text(r.skyViaBackground ? fmt::format("{:.4g} ({:.1f} %)", r.value[i], 100 * r.skyShare[i])
                                                 : fmt::format("{:.4g} ({:+.1f} %)", r.value[i], 100 * r.error[i])));
    }
    full.insert(full.end(), {timing(r.bounceSeconds, "{:.4f}"), timing(r.stageSeconds, "{:.3f}"),
                             timing(bounceRatio, "{:.2f}"), timing(stageRatio, "{:.3f}")});
    brief.insert(brief.end(),
                 {timed ? T::number(r.bounceSeconds, "{:.4f}") : T::text("-"),
                  timed ? T::number(r.stageSeconds, "{:.3f}") : T::text("-"),
                  T::text(timed && r.skyViaBackground ? fmt::format("{:.2f}, {:.3f}", bounceRatio, stageRatio) : "")});
    tables.addRow(full, brief);
  }
  section.csvFiles.emplace_back("sky_via_background.csv", tables.csv);
  StudyTable shares({"estimator", "material", "sky share of E_bkg (area-weighted)"});
  for (const MaterialShare& m : materials) {
    shares.addRow({T::text(m.estimator), T::text(m.material), T::number(m.skyShare, "{:.4f}")});
  }
  section.csvFiles.emplace_back("sky_via_background_materials.csv", shares);
  section.markdown = fmt::format(
      "One bounce at {} with the sky part of formula (6) propagated (on) or not (off). \"On\" rows give the sky "
      "part's share of E_bkg, \"off\" rows the error of leaving it out. The stage time includes building the "
      "matrix, which both share: with the transport stored, the sky part costs one more spectrum per entry "
      "instead of tracing the sky again from every background facet as the paper did. Bounce times are the "
      "fastest of three.\n\n{}\nShare of the sky part in E_bkg per material:\n\n{}",
      channelLabel, tables.shown.markdown(), shares.markdown());
  return section;
}

}  // namespace plenoscene

#include "simulate/band_fields.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace plenoscene {

std::vector<const SpectralField*> bandIntegrableFields(const RunState& run) {
  std::vector<const SpectralField*> fields{&run.E_dir, &run.E_sky};
  if (run.scene.background.estimator != BackgroundSettings::Estimator::None) {
    fields.insert(fields.end(), {&run.background.E_bkg, &run.background.E_bkg_sun, &run.background.E_bkg_sky});
  }
  fields.push_back(&run.E_in);
  for (const SpectralField& f : run.L_o) fields.push_back(&f);
  return fields;
}

std::vector<SpectralField> bandIntegratedFields(const SensorBandSettings& bands,
                                                const std::vector<const SpectralField*>& spectral,
                                                const WorkRange& facets) {
  std::vector<SpectralField> integrated;
  const std::size_t B = bands.channels.size();
  for (const SpectralField* field : spectral) {
    SpectralField out(field->name, field->unit, bands.channels, field->facetCount);
    out.qualifier = field->qualifier;
    const std::size_t C = field->channels();
    const WorkRange rows = facets.clippedTo(field->facetCount);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(rows.begin, rows.end, 4096),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t f = r.begin(); f < r.end(); ++f) {
                          const float* x = field->row(f);
                          float* y = out.row(f);
                          for (std::size_t b = 0; b < B; ++b) {
                            const std::vector<double>& w = bands.weights[b];
                            double sum = 0;
                            for (std::size_t c = 0; c < C; ++c) sum += w[c] * x[c];
                            y[b] = static_cast<float>(sum);
                          }
                        }
                      });
    integrated.push_back(std::move(out));
  }
  return integrated;
}

}  // namespace plenoscene

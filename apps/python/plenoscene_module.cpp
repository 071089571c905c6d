// The `plenoscene` Python module (pybind11, docs/python.md): scenes loaded from a file or a
// dict, the pipeline's formulas (1)–(13) run without writing files, the facets' fields as
// numpy views of the run's own arrays, and stores queried for the at-sensor radiance of
// formula (14) at points and through cameras, with the numbers of `plenoscene query`.
// The GIL is released while the library computes.
#include "atmosphere/sensor_above_surface.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "core/units.h"
#include "io/file_source.h"
#include "lightfield/lightfield_store.h"
#include "query/at_sensor_radiance.h"
#include "query/band_radiance.h"
#include "query/camera_reader.h"
#include "query/image_query.h"
#include "query/point_query.h"
#include "query/store_atmosphere.h"
#include "query/stored_surface.h"
#include "reflectance/brf_table.h"
#include "reflectance/material_reader.h"
#include "scene/scene.h"
#include "simulate/run_state.h"
#include "simulate/simulation.h"
#include "simulate/stage.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;
using namespace plenoscene;

namespace {

nlohmann::json jsonOf(const py::handle& object) {
  const std::string text = py::module_::import("json").attr("dumps")(object).cast<std::string>();
  return nlohmann::json::parse(text);
}

py::object pythonOf(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

std::size_t channelIn(const SpectralGrid& grid, double wavelength_nm, const std::string& what) {
  if (const auto c = grid.find(wavelength_nm)) return *c;
  throw InputError(fmt::format("{}: no channel at {:g} nm", what, wavelength_nm));
}

std::vector<double> wavelengthsOf(const SpectralGrid& grid) {
  std::vector<double> nm;
  for (const SpectralChannel& c : grid.channels()) nm.push_back(c.centre_nm);
  return nm;
}

// A read-only numpy view of `values` that keeps `owner` alive.
py::array_t<float> viewOf(const float* values, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                          const py::object& owner) {
  py::array_t<float> array(std::move(shape), std::move(strides), values, owner);
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
}

struct PyScene {
  std::shared_ptr<const Scene> scene;
  StageStats reading;  // how long reading the scene took
};

PyScene sceneRead(const std::function<Scene()>& read) {
  py::gil_scoped_release released;
  PyScene s;
  s.reading = measuredStep("read scene", [&] { s.scene = std::make_shared<const Scene>(read()); });
  return s;
}

// A run of formulas (1)–(13): its state holds every field the stages made.
struct PyRun {
  std::shared_ptr<const Scene> scene;
  std::unique_ptr<RunState> state;
  nlohmann::json report;

  // A spectral field by name (E_in, L_o_30_120), or its integral over the sensor bands.
  const SpectralField& field(const std::string& name, bool overBands = false) const {
    std::string names;
    const auto& banded = state->bandFields;
    for (const SpectralField* f : outputFields(*state)) {
      const bool isBand = std::any_of(banded.begin(), banded.end(), [&](const SpectralField& b) { return &b == f; });
      if (isBand != overBands) continue;
      if (f->name + f->qualifier == name) return *f;
      names += (names.empty() ? "" : ", ") + f->name + f->qualifier;
    }
    const std::string call = overBands ? "run.band" : "run.field";
    if (overBands && banded.empty()) throw InputError(call + ": the scene has no sensor_bands");
    throw InputError(call + ": no field '" + name + "' (the run holds " + names + ")");
  }
};

// Tells `progress` (a callable, or None) each step and the run's share done, from the thread
// that reports; on the calling thread it also stops the run when Python has a signal to
// raise (Ctrl-C: KeyboardInterrupt), which Python delivers on its main thread only.
// `progress` must outlive the run; the listener holds no reference of its own, so that it
// may be destroyed without the GIL.
RunProgress::Listener listenerFor(const py::object& progress) {
  const std::thread::id caller = std::this_thread::get_id();
  return [callback = &progress, caller](const std::string& step, double fraction) {
    const bool calling = std::this_thread::get_id() == caller;
    if (callback->is_none() && !calling) return;
    py::gil_scoped_acquire held;
    if (!callback->is_none()) (*callback)(step, fraction);
    if (calling && PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
}

// One run at a time: a run's stages find its progress line through RunProgress::current(),
// which is one per process.
std::mutex runs;

PyRun simulate(const PyScene& scene, const std::optional<std::string>& outDir, const py::object& progress) {
  const bool printed = py::isinstance<py::bool_>(progress) && progress.cast<bool>();
  const py::object callback = PyCallable_Check(progress.ptr()) ? progress : py::none();
  PyRun run{scene.scene, std::make_unique<RunState>(*scene.scene, true), {}};
  const SimulateOptions options{printed, true, listenerFor(callback)};
  py::gil_scoped_release released;
  const std::lock_guard<std::mutex> oneRun(runs);
  run.report = outDir ? simulateInto(*run.state, scene.reading, *outDir, options, scene.reading.seconds)
                      : simulateFields(*run.state, scene.reading, options, scene.reading.seconds);
  return run;
}

// An open store with what its queries need: the atmosphere rebuilt from its metadata and,
// when it holds one, its surface.
struct PyStore {
  std::string path;
  std::unique_ptr<const LightFieldStore> store;
  RebuiltAtmosphere atmosphere;
  std::unique_ptr<const StoredSurface> surface;

  SensorQuery query() const { return SensorQuery::ofEveryChannel(*store, *atmosphere.atmosphere, surface.get()); }
};

std::unique_ptr<PyStore> openStore(const std::string& path, const std::vector<double>& wavelengths_nm) {
  py::gil_scoped_release released;
  auto s = std::make_unique<PyStore>();
  s->path = path;
  s->store = std::make_unique<const LightFieldStore>(LightFieldStore::open(path, {wavelengths_nm, false}));
  s->atmosphere = atmosphereOfStore(*s->store, path);
  if (s->store->sheets()) s->surface = std::make_unique<const StoredSurface>(*s->store, path);
  return s;
}

// Formula (14) at sensor points looking along the opposite of (zenith, azimuth): world
// metres, degrees (azimuth from East, counter-clockwise toward North), as `query --points`.
py::array_t<float> queryPoints(const PyStore& s, const py::array_t<double, py::array::c_style | py::array::forcecast>& xyz,
                               const py::array_t<double, py::array::c_style | py::array::forcecast>& zenith_deg,
                               const py::array_t<double, py::array::c_style | py::array::forcecast>& azimuth_deg,
                               const std::optional<std::string>& bandsFile) {
  if (xyz.ndim() != 2 || xyz.shape(1) != 3) throw InputError("query_points: xyz must have shape (N, 3)");
  const py::ssize_t n = xyz.shape(0);
  if (zenith_deg.ndim() != 1 || azimuth_deg.ndim() != 1 || zenith_deg.shape(0) != n || azimuth_deg.shape(0) != n) {
    throw InputError("query_points: view_zenith_deg and view_azimuth_deg must have shape (N,) with N = len(xyz)");
  }
  const Vec3d& origin = s.store->description().origin_m;
  std::vector<SensorPoint> points(static_cast<std::size_t>(n));
  const auto p = xyz.unchecked<2>();
  const auto z = zenith_deg.unchecked<1>();
  const auto a = azimuth_deg.unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const std::string row = "query_points: row " + std::to_string(i);
    if (!(z(i) >= 0 && z(i) <= 180)) throw InputError(row + ": view_zenith_deg: expected an angle in [0, 180]");
    if (!(std::abs(a(i)) <= 360)) throw InputError(row + ": view_azimuth_deg: expected an angle in [-360, 360]");
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p(i, k))) throw InputError(row + ": xyz is not finite");
    }
    requireSensorAboveSurface(row + ": z", p(i, 2), s.store->lowerCorner_m().z + origin.z, "the store's lowest surface");
    const double zr = radiansFromDegrees(z(i)), ar = radiansFromDegrees(a(i));
    const Vec3d towardSensor(std::sin(zr) * std::cos(ar), std::sin(zr) * std::sin(ar), std::cos(zr));
    points[i] = {Vec3d(p(i, 0), p(i, 1), p(i, 2)) - origin, -towardSensor, int(i)};
  }
  const SensorQuery query = s.query();
  const std::optional<SensorBands> bands = bandsFile ? std::optional(readSensorBands(*bandsFile)) : std::nullopt;
  const std::vector<std::vector<double>> weights = bands ? queryBandWeights(*bands, query) : std::vector<std::vector<double>>{};
  RayRadiance result;
  {
    py::gil_scoped_release released;
    const PointRays rays(points);
    computeAtSensorRadiance(query, rays, false, result);
    if (bands) result.L_sensor = bandIntegrated(result.L_sensor, points.size(), weights);
  }
  const std::size_t channels = bands ? weights.size() : query.channels.size();
  py::array_t<float> out({n, static_cast<py::ssize_t>(channels)});
  std::copy(result.L_sensor.begin(), result.L_sensor.end(), out.mutable_data());
  return out;
}

py::array_t<float> render(const PyStore& s, const py::dict& camera, const std::optional<std::string>& bandsFile) {
  const CameraFile view = cameraFromJson(jsonOf(camera), "<camera dict>", *s.store);
  const SensorQuery query = s.query();
  const std::optional<SensorBands> bands = bandsFile ? std::optional(readSensorBands(*bandsFile)) : std::nullopt;
  if (bands) queryBandWeights(*bands, query);  // the bands' errors before the work
  SpectralImage image;
  {
    py::gil_scoped_release released;
    image = renderSensorImage(query, *view.camera, view.geo, nullptr, view.footprintSamples);
    if (bands) image = bandImage(image, *bands);
  }
  py::array_t<float> out({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(image.channels())});
  std::copy(image.radiance.begin(), image.radiance.end(), out.mutable_data());
  return out;
}

using Angles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// BRF = π·BRDF (formula 7) of a material (a dict as in a scene's "materials") at
// incidence, view and relative azimuth angles (degrees, 0 = backscatter), per wavelength.
py::array_t<double> brf(const py::dict& material, const std::vector<double>& wavelengths_nm, const Angles& incidence_deg,
                        const Angles& view_deg, const Angles& azimuth_deg) {
  const py::ssize_t n = incidence_deg.size();
  if (incidence_deg.ndim() != 1 || view_deg.ndim() != 1 || azimuth_deg.ndim() != 1 || view_deg.size() != n ||
      azimuth_deg.size() != n) {
    throw InputError("brf: incidence_deg, view_deg and azimuth_deg must be 1-D arrays of one length");
  }
  const SpectralGrid grid = SpectralGrid::fromList(wavelengths_nm);
  const nlohmann::json document = jsonOf(material);
  const JsonReader reader(document, "<material>", "");
  const auto model = readReflectanceModel(reader, grid, DiskFiles::inFolder(std::filesystem::current_path().string()));
  const auto zi = incidence_deg.unchecked<1>(), zv = view_deg.unchecked<1>(), phi = azimuth_deg.unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    if (!(zi(i) >= 0 && zi(i) <= 90) || !(zv(i) >= 0 && zv(i) <= 90) || !std::isfinite(phi(i))) {
      throw InputError("brf: row " + std::to_string(i) + ": zenith angles must be in [0, 90] degrees, azimuths finite");
    }
  }
  py::array_t<double> out({n, py::ssize_t(grid.size())});
  auto values = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < grid.size(); ++c) values(i, py::ssize_t(c)) = brfAt(*model, zi(i), zv(i), phi(i), c);
  }
  return out;
}

// The scene's atmosphere on its wavelengths: E0, τd toward the scene's sun and at any
// sun zenith asked for, and the path terms of formula (14) from a surface point to a sensor.
py::dict atmosphere(const PyScene& scene, const std::array<double, 3>& surface_m, const std::array<double, 3>& sensor_m,
                    const std::vector<double>& sun_zenith_deg) {
  const Atmosphere& a = *scene.scene->atmosphere;
  for (std::size_t k = 0; k < 3; ++k) {
    if (!std::isfinite(surface_m[k]) || !std::isfinite(sensor_m[k])) {
      throw InputError("atmosphere: surface_m and sensor_m must be finite (metres)");
    }
  }
  const Vec3d surface(surface_m[0], surface_m[1], surface_m[2]), sensor(sensor_m[0], sensor_m[1], sensor_m[2]);
  requireSensorAboveSurface("atmosphere: sensor_m", sensor.z, surface.z, "the surface point (surface_m)");
  const auto array = [](const std::vector<double>& v) { return py::array_t<double>(py::ssize_t(v.size()), v.data()); };
  py::dict d;
  d["wavelengths_nm"] = array(wavelengthsOf(scene.scene->grid));
  d["E0_W_m2_nm"] = array(a.extraterrestrialIrradiance());
  d["sun_zenith_deg"] = degreesFromRadians(scene.scene->sun.zenith_rad);
  d["tau_d"] = array(a.directTransmittance(scene.scene->sun.zenith_rad));
  py::list tauAt;
  for (double z : sun_zenith_deg) {
    if (!(z >= 0 && z <= 90)) throw InputError("atmosphere: sun_zenith_deg must be in [0, 90] degrees");
    tauAt.append(array(a.directTransmittance(radiansFromDegrees(z))));
  }
  d["tau_d_at"] = tauAt;
  const PathTerms path = a.path(surface, sensor);
  d["tau_u"] = array(path.transmittance);
  d["L_path_W_m2_sr_nm"] = array(path.radiance);
  d["description"] = a.description();
  return d;
}

}  // namespace

PYBIND11_MODULE(plenoscene, m) {
  m.doc() = "plenoscene: spectral light field of 3D scenes for optical remote sensing";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  m.def("brf", &brf, py::arg("material"), py::arg("wavelengths_nm"), py::arg("incidence_deg"), py::arg("view_deg"),
        py::arg("azimuth_deg"),
        "BRF (formula 7) of a material dict at each (incidence, view, relative azimuth) in degrees, relative azimuth "
        "0 = backscatter; shape (N, wavelengths)");

  m.def("atmosphere", &atmosphere, py::arg("scene"), py::arg("surface_m") = std::array<double, 3>{0, 0, 0},
        py::arg("sensor_m") = std::array<double, 3>{0, 0, 700000}, py::arg("sun_zenith_deg") = std::vector<double>{},
        "A scene's atmosphere per wavelength: E0_W_m2_nm, tau_d (the scene's sun), tau_d_at (each sun_zenith_deg), "
        "tau_u and L_path_W_m2_sr_nm of the path from surface_m to sensor_m (world metres)");

  py::class_<PyScene>(m, "Scene", "A scene (docs/scene-format.md), from a file or a dict of the same JSON")
      .def(py::init([](const py::dict& document) {
             const nlohmann::json json = jsonOf(document);
             const std::string base = std::filesystem::current_path().string();
             return sceneRead([&] { return sceneFromJson(json, "<dict>", base); });
           }),
           py::arg("document"))
      .def_static(
          "load", [](const std::string& path) { return sceneRead([&] { return loadScene(path); }); }, py::arg("path"))
      .def_property_readonly("name", [](const PyScene& s) { return s.scene->name; })
      .def_property_readonly("facet_count", [](const PyScene& s) { return s.scene->facets.size(); })
      .def_property_readonly("wavelengths_nm", [](const PyScene& s) { return wavelengthsOf(s.scene->grid); })
      .def("simulate", &simulate, py::arg("out_dir") = py::none(), py::arg("progress") = py::none(),
           "Formulas (1)-(13) on every facet, and with out_dir the files of `plenoscene simulate` "
           "(facets.ply, previews, lightfield.vdb, report.json). progress: True for the progress line on "
           "stderr, or a callable(step, run_fraction). Returns a Run.");

  py::class_<PyRun>(m, "Run", "The fields of a simulation, per facet and wavelength")
      .def_property_readonly("fields",
                             [](const PyRun& r) {
                               py::list list;
                               for (const SpectralField* f : outputFields(*r.state)) {
                                 py::dict d;
                                 d["name"] = f->name + f->qualifier;
                                 d["unit"] = f->unit;
                                 d["wavelengths_nm"] = wavelengthsOf(f->grid);
                                 if (!f->grid[0].name.empty()) {  // over sensor bands: wavelengths are centroids
                                   py::list bands;
                                   for (std::size_t b = 0; b < f->channels(); ++b) bands.append(f->grid.label(b));
                                   d["bands"] = bands;
                                 }
                                 list.append(d);
                               }
                               return list;
                             })
      .def(
          "field",
          [](const py::object& self, const std::string& name, double wavelength_nm) {
            const SpectralField& f = self.cast<const PyRun&>().field(name);
            const std::size_t c = channelIn(f.grid, wavelength_nm, "run.field('" + name + "')");
            return viewOf(f.values.data() + c, {py::ssize_t(f.facetCount)},
                          {py::ssize_t(f.channels() * sizeof(float))}, self);
          },
          py::arg("name"), py::arg("wavelength_nm"), "One wavelength of a field over the facets (a view, no copy)")
      .def(
          "array",
          [](const py::object& self, const std::string& name) {
            const SpectralField& f = self.cast<const PyRun&>().field(name);
            return viewOf(f.values.data(), {py::ssize_t(f.facetCount), py::ssize_t(f.channels())},
                          {py::ssize_t(f.channels() * sizeof(float)), py::ssize_t(sizeof(float))}, self);
          },
          py::arg("name"), "A field as (facets, wavelengths) (a view, no copy)")
      .def(
          "band",
          [](const py::object& self, const std::string& name, const std::string& band) {
            const SpectralField& f = self.cast<const PyRun&>().field(name, true);
            for (std::size_t b = 0; b < f.channels(); ++b) {
              if (f.grid.label(b) != band) continue;
              return viewOf(f.values.data() + b, {py::ssize_t(f.facetCount)},
                            {py::ssize_t(f.channels() * sizeof(float))}, self);
            }
            throw InputError("run.band('" + name + "'): no band '" + band + "'");
          },
          py::arg("name"), py::arg("band"),
          "A field integrated over one sensor band (scene key sensor_bands), over the facets (a view, no copy)")
      .def(
          "band_array",
          [](const py::object& self, const std::string& name) {
            const SpectralField& f = self.cast<const PyRun&>().field(name, true);
            return viewOf(f.values.data(), {py::ssize_t(f.facetCount), py::ssize_t(f.channels())},
                          {py::ssize_t(f.channels() * sizeof(float)), py::ssize_t(sizeof(float))}, self);
          },
          py::arg("name"), "A field integrated over the sensor bands as (facets, bands), bands by centroid (a view)")
      .def_property_readonly("report", [](const PyRun& r) { return pythonOf(r.report); })
      .def_property_readonly("facet_area_m2",
                             [](const PyRun& r) {
                               const std::vector<float>& area = r.scene->facets.area_m2;
                               py::array_t<double> out(py::ssize_t(area.size()));
                               std::copy(area.begin(), area.end(), out.mutable_data());
                               return out;
                             })
      .def_property_readonly("facet_centroid_m", [](const PyRun& r) {
        const FacetTable& facets = r.scene->facets;
        py::array_t<double> xyz({py::ssize_t(facets.size()), py::ssize_t(3)});
        auto out = xyz.mutable_unchecked<2>();
        const Vec3d& o = r.scene->mesh.origin_m;
        for (std::size_t f = 0; f < facets.size(); ++f) {
          out(f, 0) = facets.centroid_m[f].x + o.x;
          out(f, 1) = facets.centroid_m[f].y + o.y;
          out(f, 2) = facets.centroid_m[f].z + o.z;
        }
        return xyz;
      });

  py::class_<PyStore>(m, "Store", "A light-field store (docs/store-format.md) and its queries (formula 14)")
      .def_static("open", &openStore, py::arg("path"), py::arg("wavelengths_nm") = std::vector<double>{},
                  "Opens a store; only the wavelengths asked for are read (all by default)")
      .def_property_readonly("wavelengths_nm",
                             [](const PyStore& s) { return wavelengthsOf(s.store->description().grid); })
      .def("query_points", &queryPoints, py::arg("xyz"), py::arg("view_zenith_deg"), py::arg("view_azimuth_deg"),
           py::arg("bands") = py::none(),
           "L_sensor (W m-2 sr-1 nm-1), shape (N, wavelengths); with bands (a sensor-bands CSV), integrated over "
           "each band, shape (N, bands) in the order of their centroids")
      .def("render", &render, py::arg("camera"), py::arg("bands") = py::none(),
           "L_sensor (W m-2 sr-1 nm-1) of a camera (docs/query.md), shape (rows, columns, wavelengths); with bands, "
           "(rows, columns, bands)")
      .def_property_readonly("description", [](const PyStore& s) {
        nlohmann::json d = {{"path", s.path}, {"wavelengths_nm", wavelengthsOf(s.store->description().grid)}};
        return pythonOf(d);
      });
}

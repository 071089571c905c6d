"""The Python module against independent references: formula (1)'s sum, the command line's
own store of the same scene, and the store's point queries for the pixels of an image."""
import json
import os
import signal
import subprocess

import numpy as np
import pytest

import plenoscene

SOURCE = os.environ["PLENOSCENE_SOURCE"]
SCENE = os.path.join(SOURCE, "assets", "scenes", "sphere-over-ground", "scene.json")


@pytest.fixture(scope="module")
def run():
    return plenoscene.Scene.load(SCENE).simulate()


@pytest.fixture(scope="module")
def store_path(tmp_path_factory):
    out = tmp_path_factory.mktemp("simulate")
    subprocess.run([os.environ["PLENOSCENE_CLI"], "simulate", SCENE, "-o", str(out), "--quiet"], check=True)
    return str(out / "lightfield.vdb")


def test_fields_are_views_that_sum_as_formula_1(run):
    names = [f["name"] for f in run.fields]
    for name in ("E_dir", "E_sky", "E_bkg", "E_in", "L_o_0_0"):
        assert name in names
    e_in = run.field("E_in", 550)
    assert e_in.shape == (22400,)
    assert not e_in.flags.owndata and not e_in.flags.writeable  # the run's own array, not a copy
    # Formula (1): E_in = E_dir + E_sky + E_bkg, facet by facet.
    total = run.field("E_dir", 550).astype(np.float64) + run.field("E_sky", 550) + run.field("E_bkg", 550)
    np.testing.assert_allclose(e_in, total, rtol=1e-5)
    assert run.array("E_in").shape == (22400, 3)
    np.testing.assert_array_equal(run.array("E_in")[:, 1], e_in)


def test_store_points_see_the_simulated_radiance(run, store_path):
    # Reference: L_o (13) toward the zenith of open ground facets, from the simulation; a
    # sensor 1 cm above each facet looking straight down sees it through the store's surface
    # with a path of 1 cm (tau_u = 1, L_path = 0 to far below 1e-3).
    store = plenoscene.Store.open(store_path)
    assert store.wavelengths_nm == [450.0, 550.0, 650.0]
    centroid = run.facet_centroid_m
    open_ground = np.flatnonzero((np.abs(centroid[:, 0]) > 3.5) & (centroid[:, 2] < 0.01))[::500]
    assert len(open_ground) >= 10
    xyz = centroid[open_ground] + [0, 0, 0.01]
    zeros = np.zeros(len(open_ground))
    L = store.query_points(xyz, zeros, zeros)
    assert L.shape == (len(open_ground), 3)
    np.testing.assert_allclose(L, run.array("L_o_0_0")[open_ground], rtol=1e-2)


def test_render_agrees_with_point_queries_of_its_pixels(store_path):
    store = plenoscene.Store.open(store_path, wavelengths_nm=[550])
    camera = {"model": "orthographic", "view_zenith_deg": 0, "footprint_m": [-2, -1, 2, 1],
              "ground_sample_distance_m": 0.5, "sensor_altitude_m": 100, "footprint_samples": 1}
    image = store.render(camera)  # one ray through each pixel's centre
    assert image.shape == (4, 8, 1)
    # Pixel (row, column) is centred at west + (column + 1/2) gsd, north - (row + 1/2) gsd.
    rows, columns = np.mgrid[0:4, 0:8]
    xyz = np.stack([-2 + (columns.ravel() + 0.5) * 0.5, 1 - (rows.ravel() + 0.5) * 0.5, np.full(32, 100.0)], axis=1)
    points = store.query_points(xyz, np.zeros(32), np.zeros(32))
    np.testing.assert_allclose(image.reshape(32, 1), points, rtol=1e-5)


def test_sensor_bands_integrate_the_final_radiance(tmp_path, store_path):
    # Reference: a triangular response 450-550-650 nm on the wavelengths 450, 550 and 650 nm,
    # the radiance linear between them, has the weights 1/6, 2/3, 1/6 (the integrals of the
    # hat functions times the triangle, in closed form).
    srf = tmp_path / "srf.csv"
    srf.write_text("band,wavelength_nm,response\nT,450,0\nT,550,1\nT,650,0\n")
    w = np.array([1 / 6, 2 / 3, 1 / 6])
    store = plenoscene.Store.open(store_path)
    xyz = np.array([[1.0, 4.0, 0.5], [-4.0, -4.0, 2.0]])
    L = store.query_points(xyz, np.zeros(2), np.zeros(2))
    L_band = store.query_points(xyz, np.zeros(2), np.zeros(2), bands=str(srf))
    assert L_band.shape == (2, 1)
    np.testing.assert_allclose(L_band[:, 0], L @ w, rtol=1e-6)
    camera = {"model": "orthographic", "view_zenith_deg": 0, "footprint_m": [-2, -1, 2, 1],
              "ground_sample_distance_m": 0.5, "sensor_altitude_m": 100, "footprint_samples": 1}
    np.testing.assert_allclose(store.render(camera, bands=str(srf))[..., 0], store.render(camera) @ w, rtol=1e-6)
    with open(SCENE) as f:
        scene = json.load(f)
    scene["sensor_bands"] = {"file": str(srf)}
    run = plenoscene.Scene(scene).simulate()
    np.testing.assert_allclose(run.band("E_in", "T"), run.array("E_in") @ w, rtol=1e-5)
    assert run.band_array("L_o_0_0").shape == (22400, 1)
    assert [f.get("bands") for f in run.fields if f["name"] == "E_in"] == [None, ["T"]]
    results = run.report["results"]  # the spectrum and the band apart
    assert list(results["E_in"]["channels"]) == ["450nm", "550nm", "650nm"]
    assert list(results["E_in_bands"]["channels"]) == ["T"]
    outside = tmp_path / "outside.csv"
    outside.write_text("band,wavelength_nm,response\nU,400,0\nU,500,1\nU,600,0\n")
    with pytest.raises(plenoscene.InputError, match="outside.csv:2: band \"U\" responds from 400 to 600 nm"):
        store.query_points(xyz, np.zeros(2), np.zeros(2), bands=str(outside))
    with pytest.raises(plenoscene.InputError, match="no band 'V'"):
        run.band("E_in", "V")


def test_bad_input_names_the_key_or_the_value():
    with pytest.raises(plenoscene.InputError, match="/wavelengths"):
        plenoscene.Scene({"wavelengths": "x"})
    with pytest.raises(plenoscene.InputError, match="no field 'E_nope'"):
        plenoscene.Scene.load(SCENE).simulate().field("E_nope", 550)


def test_bad_queries_raise(store_path):
    store = plenoscene.Store.open(store_path)
    with pytest.raises(plenoscene.InputError, match="shape"):
        store.query_points(np.zeros((3, 2)), np.zeros(3), np.zeros(3))
    with pytest.raises(plenoscene.InputError, match="view_zenith_deg"):
        store.query_points(np.ones((1, 3)), np.array([190.0]), np.zeros(1))
    with pytest.raises(plenoscene.InputError, match="lowest surface"):
        store.query_points(np.array([[0.0, 0.0, -5.0]]), np.zeros(1), np.zeros(1))
    with pytest.raises(plenoscene.InputError, match="lightfield"):
        plenoscene.Store.open(store_path + ".missing")


def test_out_dir_gets_the_files_of_simulate_and_the_report(tmp_path):
    # Reference: the report the run returns is the report.json it wrote.
    seen = []
    run = plenoscene.Scene.load(SCENE).simulate(out_dir=str(tmp_path / "run"), progress=lambda s, f: seen.append(f))
    for name in ("facets.ply", "lightfield.vdb", "report.json"):
        assert (tmp_path / "run" / name).is_file()
    with open(tmp_path / "run" / "report.json") as f:
        assert json.load(f)["results"] == run.report["results"]
    assert run.report["stages"][0]["name"] == "read scene"
    assert len(seen) > 5 and seen[-1] == pytest.approx(1.0) and all(0 <= f <= 1 for f in seen)


def test_a_stopped_run_writes_nothing(tmp_path):
    def stop(step, fraction):
        if step == "sky":
            raise RuntimeError("stopped in " + step)

    with pytest.raises(RuntimeError, match="stopped in sky"):
        plenoscene.Scene.load(SCENE).simulate(out_dir=str(tmp_path / "run"), progress=stop)
    assert not (tmp_path / "run" / "facets.ply").exists()

    def interrupt(step, fraction):  # Ctrl-C
        os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        plenoscene.Scene.load(SCENE).simulate(progress=interrupt)


def test_brf_follows_the_published_formulas():
    # Lambertian: BRF = reflectance everywhere. RPV: Rahman, Pinty & Verstraete (1993),
    # J. Geophys. Res. 98(D11):20791, eq. 1-3 as docs/reflectance.md §3.2 writes them (rho_c = rho0),
    # evaluated here with numpy.
    zi, zv, phi = np.array([0.0, 30, 30, 45, 60]), np.array([0.0, 30, 30, 20, 70]), np.array([0.0, 0, 180, 90, 45])
    lambertian = plenoscene.brf({"model": "lambertian", "reflectance": 0.3}, [550, 650], zi, zv, phi)
    np.testing.assert_allclose(lambertian, 0.3, rtol=1e-12)
    rho0, k, theta = 0.183, 0.780, -0.1
    rpv = plenoscene.brf({"model": "rpv", "rho0": rho0, "k": k, "theta": theta}, [550], zi, zv, phi)[:, 0]
    ti, tv, p = np.radians(zi), np.radians(zv), np.radians(phi)
    mi, mv = np.cos(ti), np.cos(tv)
    cos_g = mi * mv + np.sin(ti) * np.sin(tv) * np.cos(p)
    F = (1 - theta**2) / (1 + 2 * theta * cos_g + theta**2) ** 1.5
    G = np.sqrt(np.tan(ti) ** 2 + np.tan(tv) ** 2 - 2 * np.tan(ti) * np.tan(tv) * np.cos(p))
    expected = rho0 * (mi * mv * (mi + mv)) ** (k - 1) * F * (1 + (1 - rho0) / (1 + G))
    np.testing.assert_allclose(rpv, expected, rtol=1e-12)
    with pytest.raises(plenoscene.InputError, match="/k"):
        plenoscene.brf({"model": "rpv", "rho0": 0.1}, [550], [0], [0], [0])


def test_atmosphere_obeys_beer_lambert():
    # References: Beer-Lambert over the same column, tau_d(60 deg) = tau_d(0)^m with the air
    # mass m = 1.9994 of Kasten & Young (1989) at 60 deg; the vertical path to 700 km crosses
    # the column the overhead sun's beam crosses; a path of length 0 is exact.
    scene = plenoscene.Scene.load(SCENE)
    a = plenoscene.atmosphere(scene, sensor_m=[0, 0, 700000], sun_zenith_deg=[0, 60])
    assert list(a["wavelengths_nm"]) == [450, 550, 650]
    assert np.all(a["E0_W_m2_nm"] > 1) and np.all(a["E0_W_m2_nm"] < 2.5)
    np.testing.assert_allclose(a["tau_d_at"][1], a["tau_d_at"][0] ** 1.9994, rtol=5e-3)
    np.testing.assert_allclose(a["tau_u"], a["tau_d_at"][0], rtol=1e-3)
    here = plenoscene.atmosphere(scene, surface_m=[1, 2, 3], sensor_m=[1, 2, 3])
    np.testing.assert_array_equal(here["tau_u"], 1)
    np.testing.assert_array_equal(here["L_path_W_m2_sr_nm"], 0)
    with pytest.raises(plenoscene.InputError, match="sensor_m"):
        plenoscene.atmosphere(scene, surface_m=[0, 0, 10], sensor_m=[0, 0, 5])

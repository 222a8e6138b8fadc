"""The Python module end to end: scenes, runs, references, compare, load."""
import os
import subprocess

import numpy as np
import pytest

import wavetank

SRC = os.environ.get("WAVETANK_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("WAVETANK_CLI")
FIG4 = os.path.join(SRC, "experiments", "scenes", "paper_fig4.toml")
PRE = os.path.join(SRC, "experiments", "scenes", "pretensioned_periodic.toml")


def test_scene_from_file_with_overrides():
    sc = wavetank.scene(FIG4, set={"model.s": 0.9, "time.dt": 0.2})
    d = sc.to_dict()
    assert d["model"]["s"] == 0.9
    assert d["time"]["dt"] == 0.2
    assert (sc.nx, sc.ny) == (50, 50)


def test_scene_from_dict_round_trips_through_validate():
    d = {"grid": {"nx": 12, "ny": 10}, "model": {"s": 0.8}, "time": {"t_end": 2.0},
         "disturbance": [{"amplitude": 0.01, "radius": 1.5}]}
    sc = wavetank.scene_from_dict(d)
    back = sc.to_dict()
    assert back["grid"]["nx"] == 12 and back["grid"]["ny"] == 10
    assert back["disturbance"][0]["amplitude"] == 0.01
    assert wavetank.scene_from_dict(back).to_dict() == back


@pytest.mark.parametrize("bad,key", [({"model": {"m": -4.0}}, "model.m"), ({"grid": {"nx": 2}}, "grid.nx"),
                                     ({"model": {"stiffness": 1.0}}, "model.stiffness"),
                                     ({"time": {"integrator": "leapfrog_9000"}}, "time.integrator")])
def test_bad_input_raises_scene_error_with_the_key(bad, key):
    with pytest.raises(wavetank.SceneError) as e:
        sc = wavetank.scene_from_dict(bad)
        wavetank.run(sc)
    assert e.value.key == key


def test_run_gives_numpy_arrays_that_own_the_run_buffers():
    sc = wavetank.scene(FIG4, set={"time.t_end": 4.0, "record.snapshots": [0.0, 4.0]})
    r = wavetank.run(sc)
    assert r.heights.shape == (2, 50, 50)
    assert r.positions.shape == (2, 50, 50, 3)
    assert not r.heights.flags.owndata  # a view of the run's own buffer: no copy
    assert r.series["t"][0] == 0.0 and r.series["t"][-1] == 4.0
    assert list(r.steps) == [0, 10]
    assert r.meta["run"]["status"] == "completed"
    assert r.meta["integrator"]["name"] == "symplectic_euler"


@pytest.mark.skipif(not CLI, reason="needs the command-line program (WAVETANK_CLI)")
def test_run_equals_the_command_line_result_bit_for_bit(tmp_path):
    out = tmp_path / "fig4"
    subprocess.run([CLI, "simulate", FIG4, "--set", "time.t_end=4.0", "--set", "record.snapshots=[0.0, 4.0]",
                    "--out", str(out), "--quiet"], check=True)
    disk = wavetank.load(out)
    mem = wavetank.run(wavetank.scene(FIG4, set=["time.t_end=4.0", "record.snapshots=[0.0, 4.0]"]))
    assert np.array_equal(np.asarray(disk.heights), mem.heights)
    assert np.array_equal(disk.series["energy_total"], mem.series["energy_total"])
    assert disk.meta["written_by"] == "wavetank"


@pytest.mark.skipif(not CLI, reason="needs the command-line program (WAVETANK_CLI)")
def test_velocities_in_memory_and_from_disk(tmp_path):
    # record.velocity: the run's velocities.npy, read back by load, equals the
    # in-process run's; without it neither has velocities
    sets = ["time.t_end=4.0", "record.snapshots=[0.0, 2.0, 4.0]", "record.velocity=true"]
    out = tmp_path / "vel"
    subprocess.run([CLI, "simulate", FIG4] + [a for s in sets for a in ("--set", s)] + ["--out", str(out), "--quiet"],
                   check=True)
    disk = wavetank.load(out)
    mem = wavetank.run(wavetank.scene(FIG4, set=sets))
    assert disk.velocities.shape == (3, 50, 50, 3)
    assert np.array_equal(np.asarray(disk.velocities), mem.velocities)
    assert np.any(mem.velocities[1] != 0)
    assert wavetank.run(wavetank.scene(FIG4, set=sets[:2])).velocities is None


def test_reference_and_compare_agree_with_a_tight_run():
    # the pre-tensioned lattice at a tiny kick: symplectic Euler at dt 0.05
    # against the scheme-exact reference differs only by the model's cubic
    # nonlinearity (relative (A/h)^2-small), far below 1e-4
    sc = wavetank.scene(PRE, set={"time.t_end": 4.0, "time.dt": 0.05, "record.snapshots": [2.0, 4.0]})
    r = wavetank.run(sc)
    ref = wavetank.reference(sc, "scheme")
    errs = wavetank.compare(r, ref)
    assert [round(e["t"], 9) for e in errs] == [2.0, 4.0]
    assert max(e["rel_l2"] for e in errs) < 1e-4
    with pytest.raises(wavetank.SceneError) as e:
        wavetank.reference(wavetank.scene(FIG4), "lattice")  # s = 1: no linear reference
    assert e.value.key == "model.s"


def test_registries():
    names = [i["name"] for i in wavetank.integrators()]
    assert "symplectic_euler" in names and "cvode_bdf" in names
    assert any(m["name"] == "spring_mass" for m in wavetank.models())


def test_load_refuses_what_is_not_a_result(tmp_path):
    with pytest.raises(ValueError):
        wavetank.load(tmp_path)


def test_xarray_view_when_installed():
    pytest.importorskip("xarray")
    r = wavetank.run(wavetank.scene(FIG4, set={"time.t_end": 4.0, "record.snapshots": [4.0]}))
    ds = r.to_xarray()
    assert ds["heights"].shape == (1, 50, 50)

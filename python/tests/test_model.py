"""Models, modes, FRF and time response from Python against the CLI (same input,
JSON output, rtol 1e-12: the same C code runs, so only the JSON's 17 significant
digits separate them), against SciPy/NumPy computing the same thing
independently, and against closed forms."""
import json
import math
import os

import pytest

from conftest import EXAMPLES, cli_json, close, run_cli

np = pytest.importorskip("numpy")
import vibra  # noqa: E402

THREE = os.path.join(EXAMPLES, "three-storey.yaml")
LOADS = os.path.join(EXAMPLES, "three-storey-loads.yaml")

# High-entropy values: a chain with a massless node (Guyan) and Rayleigh damping.
CHAIN = {
    "name": "chain with a massless node",
    "masses": [{"dof": "a", "m": 2.385}, {"dof": "b", "m": 1.7321}, {"dof": "c", "m": 0.913}],
    "springs": [{"between": ["ground", "a"], "k": 1234.5}, {"between": ["a", "b"], "k": 987.6},
                {"between": ["b", "node"], "k": 2345.6}, {"between": ["node", "c"], "k": 543.21},
                {"between": ["c", "ground"], "k": 321.09, "name": "end"}],
    "dampers": [{"between": ["a", "b"], "c": 1.3579}],
    "damping": {"rayleigh": {"alpha": 0.0371, "beta": 2.1e-4}},
}
CHAIN_YAML = """name: chain with a massless node
masses:
  - {dof: a, m: 2.385}
  - {dof: b, m: 1.7321}
  - {dof: c, m: 0.913}
springs:
  - {between: [ground, a], k: 1234.5}
  - {between: [a, b], k: 987.6}
  - {between: [b, node], k: 2345.6}
  - {between: [node, c], k: 543.21}
  - {between: [c, ground], k: 321.09, name: end}
dampers:
  - {between: [a, b], c: 1.3579}
damping:
  rayleigh: {alpha: 0.0371, beta: 2.1e-4}
"""


def test_modes_match_the_cli():
    model = vibra.Model.from_yaml(THREE)
    m = model.modes()
    want = cli_json("modes", THREE)
    assert [d["name"] for d in want["dofs"]] == model.dof_names
    close(m.total_mass_kg, want["total_mass_kg"])
    for key in ("omega_rad_s", "freq_hz", "period_s", "zeta", "damped_freq_hz", "participation"):
        close(m[key], [w[key] for w in want["modes"]], rtol=1e-12)
    close(m.effective_mass_kg, [w["effective_mass_kg"] for w in want["modes"]], rtol=1e-12)
    shape = np.array([[w["shape"][d] for w in want["modes"]] for d in model.dof_names])
    close(m.shape, shape, rtol=1e-12, atol=1e-15)
    assert m.kind == [w["kind"] for w in want["modes"]]
    assert m.proportional == want["proportional_damping"]


def test_modes_match_scipy_eigh():
    linalg = pytest.importorskip("scipy.linalg")
    model = vibra.Model.from_dict(CHAIN)
    mats = model.matrices()
    lam, phi = linalg.eigh(mats.K, mats.M)
    m = model.modes()
    close(m.lambda_rad2_s2, lam, rtol=1e-11)  # both LAPACK; different drivers
    close(m.omega_rad_s, np.sqrt(lam), rtol=1e-11)
    # Shapes by residual and orthogonality, never entry by entry.
    P = m.shape_retained
    K, M = mats.K, mats.M
    res = np.linalg.norm(K @ P - M @ P * m.lambda_rad2_s2) / (np.linalg.norm(K) *
                                                              np.linalg.norm(P))
    assert res < 20 * P.shape[0] * np.finfo(float).eps
    close(P.T @ M @ P, np.eye(P.shape[1]), atol=1e-12)
    assert m.shape.shape == (4, 3)  # every model DOF, the massless node included
    assert model.dof_names == ["a", "b", "c", "node"]


def test_from_dict_equals_the_yaml_reader(tmp_path):
    f = tmp_path / "chain.yaml"
    f.write_text(CHAIN_YAML)
    a, b = vibra.Model.from_dict(CHAIN).modes(), vibra.Model.from_yaml(str(f)).modes()
    for key in ("freq_hz", "zeta", "shape", "effective_mass_kg"):
        assert np.array_equal(a[key], b[key]), key
    c = vibra.Model.from_yaml_string(CHAIN_YAML).modes()
    assert np.array_equal(a.freq_hz, c.freq_hz)


def test_from_dict_modal_damping_and_rotation():
    d = {"masses": [{"dof": "disc", "J": 0.25}],
         "springs": [{"between": ["ground", "disc"], "k": 1600.0}],
         "damping": {"modal": 0.031}}
    m = vibra.Model.from_dict(d).modes()
    close(m.omega_rad_s, [80.0], rtol=1e-14)  # sqrt(k/J)
    close(m.zeta, [0.031], rtol=1e-12)
    assert vibra.Model.from_dict(d).dof_kinds == ["rotation"]


def test_frf_matches_the_cli_and_a_direct_solve():
    model = vibra.Model.from_yaml(THREE)
    want = cli_json("frf", THREE, "--input", "floor1", "--output", "floor3", "--no-refine",
                    "--points", "37", "--from-hz", "0.3", "--to-hz", "9.7")
    f = np.array(want["freq_hz"])
    H = model.frf(f, "floor1", "floor3")
    close(H.real, want["re"], rtol=1e-12, atol=1e-25)
    close(H.imag, want["im"], rtol=1e-12, atol=1e-25)
    mats = model.matrices()
    w = 2 * np.pi * f
    direct = np.array([np.linalg.solve(mats.K + 1j * wi * mats.C - wi ** 2 * mats.M,
                                       np.eye(3)[:, 0])[2] for wi in w])
    close(np.abs(H - direct), np.zeros(f.size), atol=1e-9 * np.abs(direct).max())


def test_frf_quantities_and_modal_method():
    classical = {k: v for k, v in CHAIN.items() if k != "dampers"}  # Rayleigh only
    model = vibra.Model.from_dict(classical)
    f = np.linspace(0.5, 9.5, 19)
    H = model.frf(f, "a", "c")
    Hm = model.frf(f, "a", "c", method="modal")  # classical damping: modal superposition exact
    close(np.abs(Hm - H), np.zeros(f.size), atol=1e-10 * np.abs(H).max())
    A = model.frf(f, "a", "c", quantity="accelerance")
    want = -(2 * np.pi * f) ** 2 * H
    close(np.abs(A - want), np.zeros(f.size), atol=1e-13 * np.abs(want).max())
    T = model.frf(f, response="c", quantity="transmissibility")
    assert T.shape == f.shape and np.all(np.isfinite(T))


def test_simulate_matches_the_cli(tmp_path):
    model = vibra.Model.from_yaml(LOADS)
    r = model.simulate(1.0, dt_s=0.01)
    want = cli_json("simulate", LOADS, "--duration", "1", "--dt", "0.01")
    rows = want["samples"]
    assert want["dofs"] == model.dof_names
    close(r.t_s, [row["t_s"] for row in rows], rtol=1e-12, atol=1e-15)
    for key in ("x", "v", "a"):
        close(r[key], [row[key] for row in rows], rtol=1e-12, atol=1e-20)


def test_simulate_free_vibration_closed_form():
    k, m, x0, v0 = 3.95e5, 1000.0, 0.0123, -0.0456
    model = vibra.Model.from_dict({"masses": [{"dof": "x", "m": m}],
                                   "springs": [{"between": ["ground", "x"], "k": k}]})
    w = math.sqrt(k / m)
    for method in ("exact", "newmark", "rk45"):
        r = model.simulate(0.5, dt_s=1e-4, method=method,
                           initial=[{"dof": "x", "x": x0, "v": v0}])
        want = x0 * np.cos(w * r.t_s) + v0 / w * np.sin(w * r.t_s)
        tol = {"exact": 1e-12, "newmark": 1e-3, "rk45": 1e-6}[method]
        close(r.x[:, 0], want, atol=tol * abs(x0))


def test_simulate_harmonic_load_steady_state():
    k, m, c, F, f = 2500.0, 1.3, 3.1, 7.7, 4.2
    model = vibra.Model.from_dict({"masses": [{"dof": "x", "m": m}],
                                   "springs": [{"between": ["ground", "x"], "k": k}],
                                   "dampers": [{"between": ["ground", "x"], "c": c}]})
    r = model.simulate(30.0, dt_s=0.002, loads=[{"kind": "harmonic", "dof": "x",
                                                 "amplitude": F, "freq_hz": f}])
    w = 2 * np.pi * f
    amp = F / math.hypot(k - m * w * w, c * w)  # transient decays as exp(-c t / 2m): e^-36
    close(np.abs(r.x[r.t_s > 25, 0]).max(), amp, rtol=1e-4)


def test_bad_yaml_raises_with_file_line_key(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("name: bad\nmasses:\n  - {dof: a, m: 1.0}\nsprings:\n"
                 "  - {between: [ground, a], k: abc}\n")
    with pytest.raises(vibra.VibraError) as e:
        vibra.Model.from_yaml(str(f))
    err = e.value
    assert err.file == str(f) and err.line == 5 and "springs[1].k" in (err.key or err.message)
    assert err.status == -5 and err.exit_code == 2
    code, _, stderr = run_cli("modes", str(f), check=False)
    assert code == 2 and err.message in stderr


def test_unknown_key_and_missing_file():
    with pytest.raises(vibra.VibraError) as e:
        vibra.Model.from_yaml_string("name: x\nmass:\n  - {dof: a, m: 1}\n", "inline.yaml")
    assert e.value.file == "inline.yaml" and e.value.line == 2 and "masses" in e.value.message
    with pytest.raises(vibra.VibraError) as e:
        vibra.Model.from_yaml("/nonexistent/model.yaml")
    assert e.value.status == -3 and e.value.exit_code == 3


def test_from_dict_errors():
    with pytest.raises(vibra.VibraError) as e:
        vibra.Model.from_dict({"masses": [{"dof": "a", "m": -1.0}]})
    assert e.value.key == "masses[1]"
    with pytest.raises(vibra.VibraError) as e:  # a massless node joined by one element only
        vibra.Model.from_dict({"masses": [{"dof": "a", "m": 1.0}],
                               "springs": [{"between": ["ground", "a"], "k": 5.0},
                                           {"between": ["a", "typo"], "k": 5.0}]})
    assert "typo" in e.value.message
    with pytest.raises(ValueError):
        vibra.Model.from_dict({"mases": []})
    with pytest.raises(ValueError):
        vibra.Model.from_dict({"masses": [{"dof": "a", "m": float("nan")}]})
    with pytest.raises(TypeError):
        vibra.Model.from_dict([1, 2])
    with pytest.raises(TypeError):
        vibra.Model.from_yaml(42)


def test_argument_errors_before_the_c_call():
    model = vibra.Model.from_yaml(THREE)
    with pytest.raises(ValueError):
        model.frf([1.0], "floor1", "roof")
    with pytest.raises(TypeError):
        model.frf(np.array([1 + 2j]), "floor1", "floor2")
    with pytest.raises(ValueError):
        model.frf(np.ones((2, 2)), "floor1", "floor2")
    with pytest.raises(vibra.VibraError):
        model.frf([1.0], "floor1", "floor2", quantity="receptivity")
    with pytest.raises(TypeError):
        model.simulate(1.0, bogus=3)


def test_numerical_failure_raises():
    # Newmark with a step far above T_min/10 is refused (VB_ERANGE, a bad argument).
    model = vibra.Model.from_yaml(THREE)
    with pytest.raises(vibra.VibraError) as e:
        model.simulate(1.0, dt_s=0.2, method="newmark")
    assert e.value.status == -12 and "step" in e.value.message


def test_model_close_and_context():
    with vibra.Model.from_yaml(THREE) as model:
        assert len(model.modes().freq_hz) == 3
    with pytest.raises(ValueError):
        model.modes()


def test_ground_motion_from_the_file_and_from_arrays():
    path = os.path.join(EXAMPLES, "sdof-ground.yaml")
    model = vibra.Model.from_yaml(path)
    r = model.simulate(2.0, dt_s=0.005)
    want = cli_json("simulate", path, "--duration", "2", "--dt", "0.005")
    assert want["relative_to_ground"]
    close(r.x, [row["x"] for row in want["samples"]], rtol=1e-12, atol=1e-20)
    table = np.loadtxt(os.path.join(EXAMPLES, "data", "ground-accel.csv"), delimiter=",",
                       skiprows=2)
    d = {"masses": [{"dof": "x", "m": 1000.0}],
         "springs": [{"between": ["ground", "x"], "k": 3.95e5}],
         "dampers": [{"between": ["ground", "x"], "c": 1.26e3}]}
    r2 = vibra.Model.from_dict(d).simulate(
        2.0, dt_s=0.005, loads=[{"kind": "ground_acceleration", "t_s": table[:, 0],
                                 "value": 9.81 * table[:, 1]}])
    close(r2.x, r.x, rtol=1e-12, atol=1e-20)


def test_threads_give_the_serial_results():
    import concurrent.futures
    model = vibra.Model.from_dict(CHAIN)
    f = np.linspace(0.1, 12.0, 400)
    serial = [model.frf(f, "a", x) for x in ("a", "b", "c", "node")] * 4
    with concurrent.futures.ThreadPoolExecutor(4) as ex:
        par = list(ex.map(lambda x: model.frf(f, "a", x), ["a", "b", "c", "node"] * 4))
    for s, p in zip(serial, par):
        assert np.array_equal(s, p)

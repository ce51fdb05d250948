"""The sparse path of Model.modes (shift-invert Lanczos on CHOLMOD factors)
against the CLI (`vibra modes --sparse`), the closed form of a fixed-edge
lattice, the dense solver, and Sturm counts."""
import math

import pytest

from conftest import cli_json, close

np = pytest.importorskip("numpy")
import vibra  # noqa: E402

NX, NY, M, K = 23, 17, 1.7, 2385.0  # 391 DOFs, distinct low eigenvalues


def lattice():
    """A rectangular lattice of masses joined by springs, edges to ground."""
    name = lambda i, j: "m%d_%d" % (i, j)  # noqa: E731
    d = {"name": "lattice", "masses": [], "springs": []}
    for i in range(NX):
        for j in range(NY):
            d["masses"].append({"dof": name(i, j), "m": M})
            for di, dj in ((1, 0), (0, 1)):
                a, b = i + di, j + dj
                other = name(a, b) if a < NX and b < NY else "ground"
                d["springs"].append({"between": [name(i, j), other], "k": K})
            if i == 0:
                d["springs"].append({"between": ["ground", name(i, j)], "k": K})
            if j == 0:
                d["springs"].append({"between": ["ground", name(i, j)], "k": K})
    return d


def exact_lambda():
    i, j = np.arange(1, NX + 1), np.arange(1, NY + 1)
    s = lambda n, k: 4 * np.sin(k * math.pi / (2 * (n + 1))) ** 2  # noqa: E731
    return np.sort((K / M) * (s(NX, i)[:, None] + s(NY, j)[None, :]).ravel())


@pytest.fixture(scope="module")
def model_file(tmp_path_factory):
    d = lattice()
    lines = ["name: lattice", "masses:"]
    lines += ["  - {dof: %s, m: %r}" % (m["dof"], m["m"]) for m in d["masses"]]
    lines += ["springs:"]
    lines += ["  - {between: [%s, %s], k: %r}" % (s["between"][0], s["between"][1], s["k"])
              for s in d["springs"]]
    path = tmp_path_factory.mktemp("lat") / "lattice.yaml"
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def test_sparse_modes_match_the_cli_and_the_closed_form(model_file):
    model = vibra.Model.from_yaml(model_file)
    calls = []
    m = model.modes(n_modes=6, sparse=True, progress=lambda done, total: calls.append(done))
    assert m.sparse and calls and calls[-1] > 0
    want = cli_json("modes", model_file, "--sparse", "--modes", "6")
    close(m.freq_hz, [w["freq_hz"] for w in want["modes"]], rtol=1e-12)
    close(m.residual, [w["residual"] for w in want["modes"]], rtol=1e-6, atol=1e-18)
    shape = np.array([[w["shape"][d] for w in want["modes"]] for d in model.dof_names])
    close(m.shape, shape, rtol=1e-9, atol=1e-12)
    close(m.lambda_rad2_s2, exact_lambda()[:6], rtol=1e-10)
    assert np.all(m.residual < 1e-8)


def test_sparse_equals_dense_and_from_dict():
    model = vibra.Model.from_dict(lattice())
    s = model.modes(n_modes=8, sparse=True)
    d = model.modes(n_modes=8)  # small model: the dense path, cut to 8 modes
    assert not d.sparse and d.freq_hz.size == 8 and d.shape.shape == (NX * NY, 8)
    close(s.freq_hz, d.freq_hz, rtol=1e-10)
    close(s.effective_mass_kg, d.effective_mass_kg, rtol=1e-6, atol=1e-9 * d.total_mass_kg)
    # shapes by M-orthogonality against the dense ones (|cos| = 1 mode by mode)
    close(np.abs(np.sum(s.shape * d.shape, axis=0)) * M, np.ones(8), rtol=1e-8)


def test_sparse_band_is_complete_by_sturm_counts():
    model = vibra.Model.from_dict(lattice())
    lam = exact_lambda()
    lo, hi = math.sqrt(lam[10]) / (2 * math.pi) * 0.999, math.sqrt(lam[30]) / (2 * math.pi) * 1.001
    m = model.modes(band_hz=(lo, hi))
    inside = lam[(lam >= (2 * math.pi * lo) ** 2) & (lam <= (2 * math.pi * hi) ** 2)]
    assert m.sturm_count == inside.size == m.freq_hz.size
    close(m.lambda_rad2_s2, inside, rtol=1e-10)


def test_sparse_errors():
    model = vibra.Model.from_dict(lattice())
    with pytest.raises(ValueError):
        model.modes(n_modes=0)
    with pytest.raises(ValueError):
        model.modes(n_modes=3, band_hz=(1, 2))
    with pytest.raises(ValueError):
        model.modes(band_hz=(1, 2), sparse=False)
    with pytest.raises(vibra.VibraError) as e:
        model.modes(n_modes=NX * NY, sparse=True)
    assert e.value.status == -1
    with pytest.raises(TypeError):
        model.modes(n_modes=3, sparse=True, progress=42)


def test_sparse_frf_equals_the_dense_path():
    d = lattice()
    d["dampers"] = [{"between": ["m0_0", "m5_7"], "c": 3.7}]
    d["damping"] = {"rayleigh": {"alpha": 0.03, "beta": 1.1e-4}}
    model = vibra.Model.from_dict(d)
    f = np.linspace(0.0, 12.0, 41)
    calls = []
    Hs = model.frf(f, "m3_4", "m11_9", sparse=True, threads=1,
                   progress=lambda done, total: calls.append((done, total)))
    Hd = model.frf(f, "m3_4", "m11_9")
    close(np.abs(Hs - Hd), np.zeros(f.size), atol=1e-10 * np.abs(Hd).max())
    assert calls and calls[-1][0] == calls[-1][1] == f.size
    T = model.frf(f, response="m11_9", quantity="transmissibility", sparse=True)
    Td = model.frf(f, response="m11_9", quantity="transmissibility")
    close(np.abs(T - Td), np.zeros(f.size), atol=1e-10 * np.abs(Td).max())


def test_sparse_frf_through_a_massless_node():
    # Guyan condensation is exact for the receptance between DOFs with mass.
    d = {"masses": [{"dof": "a", "m": 2.385}, {"dof": "c", "m": 0.913}],
         "springs": [{"between": ["ground", "a"], "k": 1234.5},
                     {"between": ["a", "node"], "k": 2345.6},
                     {"between": ["node", "c"], "k": 543.21},
                     {"between": ["node", "ground"], "k": 99.9}],
         "dampers": [{"between": ["a", "c"], "c": 0.77}]}
    model = vibra.Model.from_dict(d)
    f = np.linspace(0.2, 9.0, 23)
    Hs, Hd = model.frf(f, "a", "c", sparse=True), model.frf(f, "a", "c")
    close(np.abs(Hs - Hd), np.zeros(f.size), atol=1e-11 * np.abs(Hd).max())
    with pytest.raises(ValueError):
        model.frf(f, "a", "c", sparse=True, method="modal")


def test_sparse_newmark_and_hht_equal_the_dense_integrators(tmp_path):
    import os
    from conftest import EXAMPLES
    src = os.path.join(EXAMPLES, "three-storey-loads.yaml")
    with pytest.raises(ValueError):  # modal damping ratios: not on the sparse path
        vibra.Model.from_yaml(src).simulate(0.1, dt_s=0.002, sparse=True)
    text = open(src).read().replace("modal: 0.05", "rayleigh: {alpha: 0.21, beta: 0.0023}")
    text = text.replace("file: data/", "file: %s/data/" % EXAMPLES)
    assert "rayleigh" in text and EXAMPLES in text
    path = tmp_path / "loads-rayleigh.yaml"
    path.write_text(text)
    model = vibra.Model.from_yaml(str(path))
    for method in ("newmark", "hht"):
        d = model.simulate(1.0, dt_s=0.002, method=method)
        calls = []
        s = model.simulate(1.0, dt_s=0.002, method=method, sparse=True,
                           progress=lambda done, total: calls.append(done))
        assert s.dof_names == d.dof_names and calls
        close(s.t_s, d.t_s, rtol=1e-14, atol=1e-15)
        for key in ("x", "v", "a"):
            close(s[key], d[key], rtol=1e-9, atol=1e-10 * np.abs(d[key]).max())
    one = model.simulate(1.0, dt_s=0.002, method="newmark", sparse=True, dofs=["floor3"])
    assert one.dof_names == ["floor3"] and one.x.shape == (d.t_s.size, 1)
    dn = model.simulate(1.0, dt_s=0.002, method="newmark")
    close(one.x[:, 0], dn.x[:, 2], rtol=1e-9, atol=1e-10 * np.abs(dn.x[:, 2]).max())
    with pytest.raises(vibra.VibraError):
        model.simulate(1.0, dt_s=0.002, method="rk45", sparse=True)
    with pytest.raises(TypeError):
        model.simulate(1.0, dt_s=0.002, sparse=True, rtol=1e-6)

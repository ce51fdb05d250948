"""Response spectra, shock spectra, ground-motion measures and signal analysis
from Python against the CLI on the same files (rtol 1e-12), against SciPy
(welch, periodogram, lsim) computing the same quantity, and closed forms."""
import math

import pytest

from conftest import cli_json, close, run_cli

np = pytest.importorskip("numpy")
import vibra  # noqa: E402


@pytest.fixture(scope="module")
def record(tmp_path_factory):
    """A synthetic ground-motion record (m/s², dt 0.01 s) written with 17 digits."""
    rng = np.random.default_rng(20261217)
    dt, n = 0.01, 3001
    t = np.arange(n) * dt
    env = (t / 2.0) ** 2 * np.exp(-t / 2.0)
    a = env * (1.7 * np.sin(2 * np.pi * 1.37 * t) + rng.standard_normal(n))
    path = tmp_path_factory.mktemp("rec") / "record.csv"
    np.savetxt(path, np.c_[t, a], delimiter=",", header="t_s,accel_m_s2", comments="",
               fmt="%.17g")
    return str(path), a, dt


@pytest.fixture(scope="module")
def machine(tmp_path_factory):
    """A machine-like acceleration signal: 1x, 2x, noise (fs 5120 Hz)."""
    rng = np.random.default_rng(5)
    fs, n = 5120.0, 65536
    t = np.arange(n) / fs
    x = (1.9 * np.sin(2 * np.pi * 24.65 * t) + 0.37 * np.sin(2 * np.pi * 49.3 * t + 0.4)
         + 0.05 * rng.standard_normal(n))
    path = tmp_path_factory.mktemp("sig") / "machine.csv"
    np.savetxt(path, np.c_[t, x], delimiter=",", header="t_s,acc_m_s2", comments="",
               fmt="%.17g")
    return str(path), x, fs


def test_read_record_and_signal_round_trip(record, machine):
    path, a, dt = record
    r = vibra.read_record(path)
    close(r.accel_m_s2, a, rtol=0)  # the 17 digits written read back exactly
    close(r.dt_s, dt, rtol=1e-12)
    s = vibra.read_signal(machine[0])
    close(s.x, machine[1], rtol=0)
    assert s.names == ["acc_m_s2"] and s.unit == "m/s^2" and s.data.shape == (1, 65536)
    close(s.fs_hz, machine[2], rtol=1e-12)


def test_rspec_matches_the_cli(record):
    path = record[0]
    rec = vibra.read_record(path)
    want = cli_json("rspec", path, "--damping", "0.02,0.05", "--periods", "0.05:4:23")
    got = vibra.rspec(rec.accel_m_s2, rec.dt_s, damping=[0.02, 0.05],
                      periods_s=np.array(want["periods_s"] if "periods_s" in want else
                                         want["period_s"]))
    spectra = want["spectra"]
    for d, sp in enumerate(spectra):
        for q in ("sd_m", "sv_m_s", "sa_m_s2", "psv_m_s", "psa_m_s2", "t_sd_s"):
            close(got[q][d], sp[q], rtol=1e-12, atol=1e-300)


def test_rspec_sdof_against_scipy_lsim(record):
    signal = pytest.importorskip("scipy.signal")
    _, a, dt = record
    T, z = 0.7391, 0.05  # dt = T/74: no resampling
    w = 2 * math.pi / T
    got = vibra.rspec(a, dt, damping=[z], periods_s=[T])
    sys = signal.lti([-1.0], [1.0, 2 * z * w, w * w])  # u'' + 2ζωu' + ω²u = -a
    t = np.arange(a.size) * dt
    _, u, _ = signal.lsim(sys, a, t, interp=True)  # piecewise-linear input, as Nigam-Jennings
    # lsim's matrix exponential and the closed-form recurrence agree to rounding; the
    # peak is taken at the samples by both.
    close(got.sd_m[0, 0], np.abs(u).max(), rtol=1e-9)
    close(got.psa_m_s2[0, 0], w * w * np.abs(u).max(), rtol=1e-9)


def test_rspec_quantities_subset(record):
    _, a, dt = record
    r = vibra.rspec(a, dt, periods_s=[0.2, 1.0], quantities=["psa_m_s2"])
    assert "psa_m_s2" in r and "sd_m" not in r and r.psa_m_s2.shape == (1, 2)
    full = vibra.rspec(a, dt, periods_s=[0.2, 1.0])
    close(r.psa_m_s2, full.psa_m_s2, rtol=0)


def test_gm_matches_the_cli(record):
    path = record[0]
    rec = vibra.read_record(path)
    want = cli_json("gm", path)
    got = vibra.gm(rec.accel_m_s2, rec.dt_s)
    for k in ("pga_m_s2", "t_pga_s", "pgv_m_s", "t_pgv_s", "pgd_m", "t_pgd_s", "cav_m_s",
              "d5_95_s", "t5_s", "t95_s", "predominant_period_s"):
        close(got[k], want[k], rtol=1e-12)
    close(got.arias_m_s, want["arias_intensity_m_s"], rtol=1e-12)
    # Arias intensity by its definition, pi/(2g) dt Σ a² (the 'samples' rule).
    close(got.arias_m_s, math.pi / (2 * 9.80665) * rec.dt_s * np.sum(rec.accel_m_s2 ** 2),
          rtol=1e-12)


def test_srs_matches_the_cli(record):
    path, a, dt = record
    f = vibra.srs_freqs_octave(1, 10, 6)
    got = vibra.srs(a, 1 / dt, f, zeta=0.031, quantity="pseudo-velocity", pulse_end_s=4.5)
    # With the primary interval ending near the envelope's peak both intervals matter:
    # the maximax takes the primary peak at some frequencies, the residual at others.
    assert np.any(got.primary > got.residual) and np.any(got.residual > got.primary)
    for peak in ("maximax", "primary", "residual", "positive", "negative"):
        want = cli_json("srs", path, "--freqs", "1:10", "--per-octave", "6", "--peak", peak,
                        "--damping", "0.031", "--quantity", "pseudo-velocity",
                        "--pulse-end", "4.5")
        close(f, want["freq_hz"], rtol=1e-12)
        close(got[peak], want["value"], rtol=1e-12)


def test_spectrum_matches_scipy_welch(machine):
    signal = pytest.importorskip("scipy.signal")
    _, x, fs = machine
    got = vibra.spectrum(x, fs, nfft=2048)  # defaults: Hann, 50 %, PSD, mean removed
    f, p = signal.welch(x, fs, window="hann", nperseg=2048, noverlap=1024, detrend="constant",
                        scaling="density")
    close(got.freq_hz, f, rtol=1e-14, atol=1e-12)
    close(got.value, p, rtol=1e-9, atol=1e-12 * p.max())
    rect = vibra.spectrum(x[:4096], fs, nfft=4096, window="rect", scaling="psd", detrend=False)
    f, p = signal.periodogram(x[:4096], fs, window="boxcar", detrend=False)
    close(rect.value, p, rtol=1e-9, atol=1e-12 * p.max())


def test_spectrum_matches_the_cli(machine):
    path, x, _ = machine
    want = cli_json("spectrum", path, "--nfft", "4096", "--scaling", "rms", "--window",
                    "flattop")
    got = vibra.spectrum(x, want["fs_hz"], nfft=4096, scaling="rms", window="flattop")
    close(got.freq_hz, want["freq_hz"], rtol=1e-12)
    close(got.value, want["value"], rtol=1e-12, atol=1e-300)
    assert got.n_averages == want["n_averages"]


def test_levels_match_the_cli(machine):
    path, x, _ = machine
    want = cli_json("levels", path, "--group", "2", "--foundation", "flexible")
    got = vibra.levels(x, want["fs_hz"], group=2, foundation="flexible")
    for k in ("rms", "peak", "peak_to_peak", "mean", "kurtosis", "skewness",
              "velocity_rms_mm_s"):
        close(got[k], want[k], rtol=1e-12)
    close(got.crest, want["crest_factor"], rtol=1e-12)
    assert got.zone == want["iso10816_3"]["zone"]
    # A sine's velocity RMS: A / (2 pi f sqrt 2) summed in quadrature (noise aside).
    v = math.hypot(1.9 / (2 * math.pi * 24.65), 0.37 / (2 * math.pi * 49.3)) / math.sqrt(2)
    close(got.velocity_rms_mm_s, 1000 * v, rtol=2e-3)


def test_analyze_matches_the_cli(machine):
    path, x, _ = machine
    want = cli_json("analyze", path, "--rpm", "1479")
    got = vibra.analyze(x, vibra.read_signal(path).fs_hz, rpm=1479)
    close(got.velocity_rms_mm_s, want["velocity_rms_mm_s"], rtol=1e-12)
    assert [f["fault"] for f in got.findings] == [f["fault"] for f in want["findings"]]
    for g, w in zip(got.lines, want["lines"]):
        assert g["label"] == w["label"] and g["found"] == w["found"]
        close(g["amplitude"], w["amplitude"], rtol=1e-12)
    assert got.findings and got.findings[0]["fault"] == "unbalance"


@pytest.fixture(scope="module")
def decay(tmp_path_factory):
    fs, z, fn = 1000.0, 0.021, 7.3
    t = np.arange(6000) / fs
    wn = 2 * math.pi * fn
    x = np.exp(-z * wn * t) * np.sin(wn * math.sqrt(1 - z * z) * t + 0.3)
    path = tmp_path_factory.mktemp("dec") / "decay.csv"
    np.savetxt(path, np.c_[t, x], delimiter=",", header="t_s,disp_m", comments="", fmt="%.17g")
    return str(path), x, fs, z, fn


def test_damping_matches_the_cli_and_the_decay(decay):
    path, x, fs, z, fn = decay
    fs_file = vibra.read_signal(path).fs_hz
    for method in ("logdec", "fit"):
        want = cli_json("damping", path, "--method", method)
        got = vibra.damping(x, fs_file, method=method)
        close(got.zeta, want["zeta"], rtol=1e-12)
        close(got.freq_hz, want["freq_hz"], rtol=1e-12)
        close(got.zeta, z, rtol={"logdec": 1e-3, "fit": 1e-8}[method])
        close(got.freq_hz, fn, rtol=1e-6)


def test_damping_halfpower_exact_for_an_sdof():
    z, fn = 0.037, 11.3
    f = np.linspace(5, 20, 30001)
    r = f / fn
    mag = 1 / np.sqrt((1 - r * r) ** 2 + (2 * z * r) ** 2)
    got = vibra.damping(freq_hz=f, mag=mag, method="halfpower")
    close(got.zeta, z, rtol=1e-4)  # linear interpolation of the half-power points
    close(got.freq_hz, fn, rtol=1e-5)


def test_signal_errors(machine, tmp_path):
    x = machine[1]
    with pytest.raises(TypeError):
        vibra.spectrum(x.astype(complex), 100.0)
    with pytest.raises(TypeError):
        vibra.spectrum(["a", "b"], 100.0)
    with pytest.raises(TypeError):
        vibra.rspec(x, "0.01")
    with pytest.raises(ValueError):
        vibra.rspec(np.ones((3, 3)), 0.01)
    with pytest.raises(ValueError):
        vibra.gm(x, float("inf"))
    with pytest.raises(vibra.VibraError) as e:
        vibra.spectrum(x[:100], 1000.0, nfft=4096)
    assert e.value.status == -1 and "nfft" in e.value.message
    with pytest.raises(vibra.VibraError):
        vibra.rspec(x, 0.01, damping=[1.5])
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,acc_m_s2\n0,1\n0.001,abc\n0.002,3\n")
    with pytest.raises(vibra.VibraError) as e:
        vibra.read_signal(str(bad))
    assert e.value.file == str(bad) and e.value.line == 3
    code, _, stderr = run_cli("levels", str(bad), check=False)
    assert code == e.value.exit_code
    with pytest.raises(ValueError):
        vibra.damping(x, 100.0, method="guess")


def test_float32_and_strided_inputs_are_converted(machine):
    _, x, fs = machine
    a = vibra.spectrum(x[::2], fs / 2, nfft=1024)
    b = vibra.spectrum(np.ascontiguousarray(x[::2]), fs / 2, nfft=1024)
    close(a.value, b.value, rtol=0)
    c = vibra.levels(x.astype(np.float32), fs)
    close(c.rms, vibra.levels(x.astype(np.float32).astype(float), fs).rms, rtol=0)


def test_analyze_bearing_envelope_matches_the_cli(tmp_path):
    import subprocess
    from conftest import ROOT
    path = str(tmp_path / "machine.csv")
    subprocess.run(["sh", ROOT + "/examples/make-signal.sh", path], check=True,
                   capture_output=True)
    geom = {"n_elements": 9, "element_diameter": 0.3126, "pitch_diameter": 1.537,
            "contact_angle_deg": 0.0}
    want = cli_json("analyze", path, "--rpm", "1480", "--bearing-geometry",
                    "n=9,d=0.3126,D=1.537,angle=0")
    sig = vibra.read_signal(path)
    got = vibra.analyze(sig.x, sig.fs_hz, rpm=1480, bearing_geometry=geom)
    assert [f["fault"] for f in got.findings] == [f["fault"] for f in want["findings"]]
    assert got.findings[0]["fault"] == "outer race"  # the fault the example plants
    for g, w in zip(got.findings, want["findings"]):
        close(g["amplitude"], w["amplitude"], rtol=1e-12)
        close(g["freq_hz"], w["freq_hz"], rtol=1e-12)
        assert g["evidence"] == w["evidence"]
    close(got.envelope.f_lo_hz, want["envelope"]["band_lo_hz"], rtol=1e-12)
    for g, w in zip(got.env_lines, want["envelope"]["lines"]):
        assert g["label"] == w["label"] and g["found"] == w["found"]

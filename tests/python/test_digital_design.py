"""Independent check of the digital (sampled-data) LQR design of
``heli-fmu analyze --controller digital`` against numpy/scipy/python-control.

Everything the Rust output is compared with is computed here from the paper's
data (``conftest.reference_matrices``, built from ``table3.csv``):

- **Sampled cost.** Φ, Γ, Qd, Rd, Nd by an independent Van Loan block
  exponential (``scipy.linalg.expm`` after LAPACK's ``dgebal`` balancing via
  ``scipy.linalg.matrix_balance`` and a power-of-two scaling of the weight
  block) and, for two cases, by 24-point Gauss–Legendre quadrature of
  ``∫ e^{Mᵀs} W e^{Ms} ds`` (a different method: the integrand is entire and
  ``‖M‖₂Ts ≤ 4.4`` for both cases, so the rule is exact to rounding). Compared in the natural
  metric of a positive semidefinite matrix, ``|ΔW_ij| / √(W_ii W_jj)``.
- **Gain.** ``scipy.linalg.solve_discrete_are(Φ, Γ, Qd, Rd, s=Nd)`` (delay 0)
  and on the delay-augmented plant ``(Φa, Γa, MzᵀQdMz, Rd, MzᵀNd)`` (delay 1),
  for all four models × {100, 50} Hz × {paper, Bryson} weights × {0, 1} delay:
  ``max|ΔK| / max|K| ≤ 1e-9``. scipy's own relative Riccati residual is checked
  (≤ 1e-12; measured ≤ 2.3e-14) before its K is used. The paper's weights give
  gains up to 9.4e3; the measured agreement is 5e-14 … 3.7e-11, the worst for
  the axial/physical model at 50 Hz (paper weights), where the Rust gain also
  agrees with scipy's gain *on the Rust Φ, Γ, Qd, Rd, Nd* only to 3e-11: the
  DARE's sensitivity (≈ 1e4 there) times the ≈ 2e-15 rounding of the sampled
  weights, on either side. (scipy's residual is 1e-15 … 2e-14, the Rust
  solver's 1e-17 … 1.3e-16.) With an *unbalanced* ``scipy.linalg.expm`` the
  Python Van Loan itself is off by up to 4e-11 (measured against a 45-digit
  evaluation during the design work) and the gains then differ by up to
  6.4e-10 — still inside 1e-9, but that is why the reference balances.
- **Margins.** The broken loops are built here from Φ, Γ and scipy's gain (the
  continuous ones from A, B and scipy's CARE gain), their frequency responses
  evaluated on a dense logarithmic grid with numpy, and the crossings found by
  ``control.stability_margins`` on that frequency data (``returnall=True``).
  The ends of the frequency axis (ω = 0 and, for digital loops, the Nyquist
  frequency π/Ts, where L is real) are evaluated directly, because
  python-control's frequency-data method only sees the open grid; then the same
  rule selects the reported margin: the gain margin closest to 0 dB and the
  phase margin smallest in magnitude (python-control's rule). Tolerance 1e-6
  (dB, degrees, relative frequency): the frequency-data method interpolates a
  cubic spline through the grid (≥ 270 points per decade), whose error is
  orders of magnitude below that (a six times denser grid changes the
  reference margins by < 1e-8). Each crossing python-control reports is then
  polished by Brent's method on the exact numpy response; one it reports where
  the exact response does not cross (an interpolation artefact) is dropped.
  The measured agreement is ≤ 2.1e-9 dB, ≤ 3e-11 degrees, ≤ 2e-12 in relative
  frequency: the tolerance is 500 times the worst case and still far below any
  margin difference that matters.
- **Bryson target.** An independent 20 s simulation of the forward-flight paper
  model: exact ZOH at 100 Hz, one-sample computation delay, measurement noise
  with the standard deviations of ``NOISE_STD`` (read from the Rust source,
  ``src/main_job/scenarios.rs``, following an alias) drawn once per sample, the feedforward target
  (the equilibrium with u = 10 ft/s, v = w = r = 0 from [A B; C 0]), controls
  saturated at ±δ_max, the controller remembering its (saturated) command.
  Checked for five noise seeds: the *commanded* (unsaturated) controls stay
  inside ±δ_max in ≥ 99 % of the samples, the RMS error of u after a 5 s
  settling time is ≤ 0.5 ft/s, and no state runs away (after 5 s every state
  stays within its Bryson allowable deviation x_max of the equilibrium).
"""

import json
import pathlib
import re
import shutil
import subprocess
import warnings

import control
import numpy as np
import pytest
import scipy.linalg
import scipy.optimize
from conftest import PAPER_Q_DIAG, PAPER_R_DIAG, reference_matrices
from scipy.optimize import linear_sum_assignment

REPO = pathlib.Path(__file__).resolve().parents[2]

MODELS = [(f, v) for f in ("axial", "forward") for v in ("paper", "physical")]
PERIODS = (0.01, 0.02)
CASES = [(f, v, ts, w, d) for f, v in MODELS for ts in PERIODS for w in ("paper", "bryson") for d in (0, 1)]

GAIN_TOLERANCE = 1e-9
WEIGHT_TOLERANCE = 1e-13
MARGIN_TOLERANCE = 1e-6
#: python-control's frequency-data grid: points over the whole range (≥ 270 per
#: decade; 24001 points change the margins by < 1e-8, and cost six times as much).
GRID_POINTS = 4001


# --------------------------------------------------------------------------- running the CLI


def cargo() -> str:
    path = shutil.which("cargo")
    if path is None:
        pytest.fail("cargo not found on PATH (needed to run `cargo run --release -- analyze`)", pytrace=False)
    return path


def analyze(*args) -> dict:
    command = [cargo(), "run", "--release", "--quiet", "--", "analyze", *args, "--json"]
    done = subprocess.run(command, cwd=REPO, capture_output=True, text=True, check=False)
    assert done.returncode == 0, f"{command} failed:\n{done.stderr}"
    return json.loads(done.stdout)


def digital_args(flight, variant, ts, weights, delay):
    return ("--flight", flight, "--variant", variant, "--controller", "digital",
            "--sample-period", repr(ts), "--delay", str(delay), "--weights", weights)


@pytest.fixture(scope="module")
def digital():
    """CLI output for every case, keyed like CASES."""
    return {case: analyze(*digital_args(*case)) for case in CASES}


@pytest.fixture(scope="module")
def continuous():
    return {(f, v): analyze("--flight", f, "--variant", v) for f, v in MODELS}


# --------------------------------------------------------------------------- independent references


def weights_of(output):
    """The weights the CLI used (inputs of the design, not results): Q, R diagonal."""
    return np.diag(output["Q_diag"]), np.diag(output["R_diag"])


def van_loan(A, B, Q, R, ts):
    """Φ, Γ and the joint weight [[Qd, Nd], [Ndᵀ, Rd]] by Van Loan's block exponential."""
    n, m = B.shape
    N = n + m
    M = np.zeros((N, N))
    M[:n, :n], M[:n, n:] = A, B
    W = scipy.linalg.block_diag(Q, R)
    beta = 2.0 ** np.round(np.log2(np.abs(W).max() / np.abs(M).max()))
    C = np.zeros((2 * N, 2 * N))
    C[:N, :N], C[:N, N:], C[N:, N:] = -M.T * ts, W * (ts / beta), M * ts
    balanced, (scale, _) = scipy.linalg.matrix_balance(C, permute=False, separate=True)
    E = scipy.linalg.expm(balanced) * scale[:, None] / scale[None, :]
    F12, F22 = E[:N, N:], E[N:, N:]
    joint = F22.T @ F12 * beta
    return F22[:n, :n], F22[:n, n:], (joint + joint.T) / 2


def quadrature(A, B, Q, R, ts, points=24):
    """The same joint weight by Gauss–Legendre quadrature of e^{Mᵀs} W e^{Ms}."""
    n, m = B.shape
    M = np.zeros((n + m, n + m))
    M[:n, :n], M[:n, n:] = A, B
    W = scipy.linalg.block_diag(Q, R)
    nodes, weights = np.polynomial.legendre.leggauss(points)
    total = np.zeros_like(M)
    for x, w in zip(nodes, weights):
        E = scipy.linalg.expm(M * (ts * (x + 1) / 2))
        total += w * (ts / 2) * (E.T @ W @ E)
    return (total + total.T) / 2


def split(joint, n=13):
    return joint[:n, :n], joint[n:, n:], joint[:n, n:]


def delayed(phi, gamma, qd, rd, nd):
    """(Φa, Γa, Qa, R, Sa) of the one-sample-delay formulation (src/control/digital.rs)."""
    n, m = gamma.shape
    phi_a = np.zeros((n + m, n + m))
    phi_a[:n, :n], phi_a[:n, n:] = phi, gamma
    gamma_a = np.zeros((n + m, m))
    gamma_a[n:] = np.eye(m)
    mz = np.hstack([phi, gamma])
    qa = mz.T @ qd @ mz
    return phi_a, gamma_a, (qa + qa.T) / 2, rd, mz.T @ nd


def dare_residual(phi, gamma, q, r, s, p):
    x = gamma.T @ p @ phi + s.T
    quadratic = x.T @ np.linalg.solve(r + gamma.T @ p @ gamma, x)
    ptp = phi.T @ p @ phi
    residual = ptp - p - quadratic + q
    scale = np.linalg.norm(q) + np.linalg.norm(ptp) + np.linalg.norm(p) + np.linalg.norm(quadratic)
    return np.linalg.norm(residual) / scale


def scipy_dlqr(phi, gamma, q, r, s):
    """K and the relative residual of scipy's P."""
    p = scipy.linalg.solve_discrete_are(phi, gamma, q, r, s=s)
    k = np.linalg.solve(r + gamma.T @ p @ gamma, gamma.T @ p @ phi + s.T)
    return k, dare_residual(phi, gamma, q, r, s, p)


def reference_design(data_dir, output, flight, variant, ts, delay):
    A, B = reference_matrices(data_dir, flight, variant)
    Q, R = weights_of(output)
    phi, gamma, joint = van_loan(A, B, Q, R, ts)
    qd, rd, nd = split(joint)
    problem = (phi, gamma, qd, rd, nd) if delay == 0 else delayed(phi, gamma, qd, rd, nd)
    k, residual = scipy_dlqr(*problem)
    return dict(A=A, B=B, phi=phi, gamma=gamma, joint=joint, problem=problem, K=k, residual=residual)


def weighted_difference(W, W_ref):
    d = np.sqrt(np.abs(np.diag(W_ref)))
    s = np.outer(d, d)
    s[s == 0] = 1.0
    return np.max(np.abs(W - W_ref) / s)


def rust_joint(output):
    qd, rd, nd = (np.array(output[k]) for k in ("Qd", "Rd", "Nd"))
    return np.block([[qd, nd], [nd.T, rd]])


def relative_max(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


# --------------------------------------------------------------------------- sampled cost


@pytest.mark.parametrize("case", [c for c in CASES if c[3] == "paper" and c[4] == 0], ids=str)
def test_sampled_plant_and_weights_match_an_independent_van_loan(digital, data_dir, case):
    flight, variant, ts, _, _ = case
    out = digital[case]
    ref = reference_design(data_dir, out, flight, variant, ts, 0)
    assert np.abs(np.array(out["Phi"]) - ref["phi"]).max() < 1e-13
    assert np.abs(np.array(out["Gamma"]) - ref["gamma"]).max() < 1e-13 * np.abs(ref["gamma"]).max()
    assert weighted_difference(rust_joint(out), ref["joint"]) < WEIGHT_TOLERANCE


@pytest.mark.parametrize("case", [("forward", "paper", 0.01, "paper", 0), ("axial", "physical", 0.02, "bryson", 0)],
                         ids=str)
def test_sampled_weights_match_quadrature(digital, data_dir, case):
    flight, variant, ts, _, _ = case
    out = digital[case]
    A, B = reference_matrices(data_dir, flight, variant)
    Q, R = weights_of(out)
    assert weighted_difference(rust_joint(out), quadrature(A, B, Q, R, ts)) < WEIGHT_TOLERANCE


# --------------------------------------------------------------------------- gains


@pytest.mark.parametrize("case", CASES, ids=str)
def test_gain_matches_scipy_solve_discrete_are(digital, data_dir, case):
    flight, variant, ts, weights, delay = case
    out = digital[case]
    # The weights used are the ones asked for (Section 4, or Bryson's rule).
    if weights == "paper":
        assert out["Q_diag"] == list(PAPER_Q_DIAG) and out["R_diag"] == list(PAPER_R_DIAG)
    else:
        assert np.allclose(np.array(out["Q_diag"]) * np.array(out["x_max"]) ** 2, 1.0, rtol=1e-14, atol=0)
        assert np.allclose(np.array(out["R_diag"]) * np.array(out["delta_max"]) ** 2, 1.0, rtol=1e-14, atol=0)
    ref = reference_design(data_dir, out, flight, variant, ts, delay)
    assert ref["residual"] < 1e-12, f"scipy's own DARE residual {ref['residual']:.1e}"
    K = np.array(out["K"])
    assert K.shape == (4, 13 + 4 * delay)
    error = relative_max(K, ref["K"])
    assert error <= GAIN_TOLERANCE, f"max|dK|/max|K| = {error:.2e}"
    # The DARE alone: scipy on the Rust sampled data.
    rust_problem = (np.array(out["Phi"]), np.array(out["Gamma"]), *split(rust_joint(out)))
    if delay == 1:
        rust_problem = delayed(*rust_problem)
    k_same_data, _ = scipy_dlqr(*rust_problem)
    assert relative_max(K, k_same_data) <= GAIN_TOLERANCE
    # Closed-loop eigenvalues (z-plane) of the reference loop.
    phi, gamma = ref["problem"][:2]
    reference = np.linalg.eigvals(phi - gamma @ ref["K"])
    ours = np.array([complex(re, im) for re, im in out["closed_loop_eigenvalues"]])
    cost = np.abs(ours[:, None] - reference[None, :])
    rows, cols = linear_sum_assignment(cost)
    assert cost[rows, cols].max() < 1e-8
    assert np.max(np.abs(ours)) < 1.0
    assert np.allclose(out["closed_loop_magnitudes"], np.abs(ours), rtol=0, atol=1e-15)


# --------------------------------------------------------------------------- margins


def frequency_response(F, G, C, points):
    n = F.shape[0]
    M = points[:, None, None] * np.eye(n)[None] - F[None]
    x = np.linalg.solve(M, np.broadcast_to(G.astype(complex), (len(points), n))[..., None])[..., 0]
    return x @ C


def continuous_loops(A, B, K):
    for i in range(4):
        yield A - B @ K + np.outer(B[:, i], K[i]), B[:, i], K[i]


def digital_loops(phi, gamma, K):
    """The broken loops of src/control/margins.rs, built from scratch."""
    n = phi.shape[0]
    for i in range(4):
        if K.shape[1] == n:
            yield phi - gamma @ K + np.outer(gamma[:, i], K[i]), gamma[:, i], K[i]
        else:
            kx, ku = K[:, :n], K[:, n:]
            F = np.zeros((n + 4, n + 4))
            F[:n, :n] = phi
            for j in range(4):
                if j != i:
                    F[:n, n + j] = gamma[:, j]
            F[n:, :n], F[n:, n:] = -kx, -ku
            G = np.zeros(n + 4)
            G[:n] = gamma[:, i]
            C = np.zeros(n + 4)
            C[n + i] = -1.0  # L = −(the command that comes back)
            yield F, G, C


def frequency_grid(F, ts):
    """Logarithmic grid plus 17 points across every lightly damped pole of F: a
    resonance of half-width σ ≪ the grid step (the forward-flight collective loop
    has one at 10.4 rad/s with σ = 0.0017 rad/s) is invisible to interpolation."""
    if ts is None:
        grid = np.logspace(-6, 8.5, GRID_POINTS)
        modes = np.linalg.eigvals(F)
        sigma, omega_d = np.abs(modes.real), np.abs(modes.imag)
        top = np.inf
    else:
        top = np.pi / ts
        grid = np.logspace(-6, np.log10(top), GRID_POINTS)[:-1]
        modes = np.linalg.eigvals(F)
        modes = modes[np.abs(modes) > 0]
        sigma, omega_d = np.abs(np.log(np.abs(modes))) / ts, np.abs(np.angle(modes)) / ts
    extra = [w + k * s / 4 for w, s in zip(omega_d, sigma) if w > 0 for k in range(-8, 9)]
    grid = np.unique(np.concatenate([grid, [w for w in extra if grid[0] < w < top]]))
    return grid


def reference_margins(F, G, C, ts=None):
    """(GM dB, PM deg, ω_pc, ω_gc): crossings located by python-control on numpy
    frequency data, each then polished by Brent's method on the exact response."""
    to_point = (lambda w: 1j * w) if ts is None else (lambda w: np.exp(1j * w * ts))
    exact = lambda w: frequency_response(F, G, C, np.array([to_point(w)]))[0]
    grid = frequency_grid(F, ts)
    L = frequency_response(F, G, C, to_point(grid))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        _, _, _, w_pc, w_gc, _ = control.stability_margins((np.abs(L), np.angle(L, deg=True), grid), returnall=True)

    def polish(w0, f):
        """The root of the exact f in the grid interval at w0 (or a neighbour);
        None when the exact f does not change sign there (an interpolation artefact)."""
        i = int(np.searchsorted(grid, w0))
        for lo, hi in ((i - 1, i), (i - 2, i - 1), (i, i + 1)):
            if 0 <= lo and hi < len(grid) and np.sign(f(grid[lo])) != np.sign(f(grid[hi])):
                return scipy.optimize.brentq(f, grid[lo], grid[hi], xtol=1e-15 * grid[hi], rtol=1e-15)
        return None

    phase, gain = [], []
    for w0 in w_pc:
        w = polish(w0, lambda w: exact(w).imag)
        if w is not None and exact(w).real < 0:
            phase.append((w, -20 * np.log10(abs(exact(w)))))
    for w0 in w_gc:
        w = polish(w0, lambda w: np.log(abs(exact(w))))
        if w is not None:
            gain.append((w, np.remainder(np.angle(exact(w), deg=True), 360.0) - 180.0))
    # The ends of the frequency axis, where L is real.
    for w in [0.0] if ts is None else [0.0, np.pi / ts]:
        with np.errstate(all="ignore"):
            value = exact(w)
        if np.isfinite(value) and value.real < 0:
            phase.append((w, -20 * np.log10(-value.real)))
    best_gm = min(phase, key=lambda c: abs(c[1]), default=(None, np.inf))
    best_pm = min(gain, key=lambda c: abs(c[1]), default=(None, np.inf))
    return best_gm[1], best_pm[1], best_gm[0], best_pm[0]


def check_margins(rust, reference, what):
    gm, pm, w_pc, w_gc = reference
    for name, got, expected in (("gain_margin_db", rust["gain_margin_db"], gm),
                                ("phase_margin_deg", rust["phase_margin_deg"], pm)):
        if np.isinf(expected):
            assert got is None, f"{what} {name}: {got}, expected infinite"
        else:
            assert got is not None and abs(got - expected) <= MARGIN_TOLERANCE, f"{what} {name}: {got} vs {expected}"
    for name, got, expected in (("phase_crossover_rad_s", rust["phase_crossover_rad_s"], w_pc),
                                ("gain_crossover_rad_s", rust["gain_crossover_rad_s"], w_gc)):
        if expected is None:
            assert got is None, f"{what} {name}: {got}"
        else:
            assert abs(got - expected) <= MARGIN_TOLERANCE * max(expected, 1.0), f"{what} {name}: {got} vs {expected}"


#: Margins are checked for: Bryson weights, one-sample delay, every model at 100
#: and 50 Hz; the paper's (stiff) weights, delay 1, every model at 100 Hz; and
#: one delay-0 design (python-control's frequency-data method costs ≈ 0.3 s a loop).
MARGIN_CASES = ([c for c in CASES if c[3] == "bryson" and c[4] == 1]
                + [c for c in CASES if c[3] == "paper" and c[2] == 0.01 and c[4] == 1]
                + [("forward", "paper", 0.01, "bryson", 0)])


CHANNELS = ["lat", "lon", "ped", "col"]


def paired_with_channels(margins, loops):
    """The FMU's margins beside the reference loops, after checking that both have every
    control channel, in order (a bare zip would pass on an empty or short list)."""
    loops = list(loops)
    assert [m["channel"] for m in margins] == CHANNELS, [m.get("channel") for m in margins]
    assert len(loops) == len(CHANNELS), f"{len(loops)} reference loops"
    return list(zip(margins, loops, strict=True))


def test_margin_pairing_refuses_missing_channels():
    loops = [object()] * 4
    margins = [{"channel": c} for c in CHANNELS]
    assert len(paired_with_channels(margins, loops)) == 4
    for bad_margins, bad_loops in [([], loops), (margins[:3], loops), (margins, loops[:3]),
                                   (margins[::-1], loops), ([], [])]:
        with pytest.raises(AssertionError):
            paired_with_channels(bad_margins, bad_loops)


@pytest.mark.parametrize("case", MARGIN_CASES, ids=str)
def test_digital_margins_match_python_control(digital, data_dir, case):
    flight, variant, ts, weights, delay = case
    out = digital[case]
    ref = reference_design(data_dir, out, flight, variant, ts, delay)
    loops = paired_with_channels(out["margins"], digital_loops(ref["phi"], ref["gamma"], ref["K"]))
    for rust, loop in loops:
        check_margins(rust, reference_margins(*loop, ts=ts), f"{case} {rust['channel']}")


@pytest.mark.parametrize("model", MODELS, ids=str)
def test_continuous_margins_match_python_control(continuous, data_dir, model):
    out = continuous[model]
    A, B = reference_matrices(data_dir, *model)
    Q, R = weights_of(out)
    P = scipy.linalg.solve_continuous_are(A, B, Q, R)
    K = np.linalg.solve(R, B.T @ P)
    for rust, loop in paired_with_channels(out["margins"], continuous_loops(A, B, K)):
        check_margins(rust, reference_margins(*loop), f"{model} {rust['channel']}")


# --------------------------------------------------------------------------- Bryson target


def rust_f64_array(name, path):
    """The literal value of `const NAME: [f64; …] = …;` in a Rust file; an alias
    (`const NAME: [f64; 13] = OTHER;`) is followed to OTHER's definition in src/."""
    text = re.sub(r"//[^\n]*", "", path.read_text())
    found = re.search(rf"const {name}: \[f64; [A-Z_0-9]+\]\s*=\s*(.*?);", text, re.S)
    assert found, f"const {name} not found in {path}"
    value = found.group(1).strip()
    if re.fullmatch(r"[A-Z_][A-Z_0-9]*", value):
        for other in sorted((REPO / "src").rglob("*.rs")):
            if re.search(rf"const {value}: \[f64;", other.read_text()):
                return rust_f64_array(value, other)
        raise AssertionError(f"{name} = {value}: definition not found in src/")
    return np.array([float(v) for v in re.findall(r"[-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?", value)])


def noise_std():
    """NOISE_STD of src/main_job/scenarios.rs (the scenarios' sensor noise)."""
    values = rust_f64_array("NOISE_STD", REPO / "src" / "main_job" / "scenarios.rs")
    assert values.shape == (13,) and np.all(values > 0), values
    return values


def equilibrium(A, B, u=10.0):
    """(x_ss, δ_ss) with u = 10 ft/s, v = w = r = 0: [A B; C 0] [x; δ] = [0; y]."""
    C = np.zeros((4, 13))
    for row, state in enumerate((0, 1, 8, 9)):  # u, v, w, r
        C[row, state] = 1.0
    bordered = np.block([[A, B], [C, np.zeros((4, 4))]])
    rhs = np.zeros(17)
    rhs[13] = u
    solution = np.linalg.solve(bordered, rhs)
    return solution[:13], solution[13:]


def simulate(phi, gamma, K, x_t, d_t, delta_max, sigma, seed, ts=0.01, duration=20.0):
    """Delay-1 digital loop with saturation and per-sample measurement noise.

    On [t_k, t_{k+1}) the plant sees m_k (the command computed at t_{k−1}); at t_k the
    controller computes c_k = δ_t − Kx (y_k − x_t) − Ku (m_k − δ_t) from the noisy
    measurement y_k, saturates it, and remembers the saturated command.
    """
    rng = np.random.default_rng(seed)
    kx, ku = K[:, :13], K[:, 13:]
    steps = int(round(duration / ts))
    x, memory = np.zeros(13), np.zeros(4)
    states, commands = np.empty((steps, 13)), np.empty((steps, 4))
    for k in range(steps):
        y = x + sigma * rng.standard_normal(13)
        command = d_t - kx @ (y - x_t) - ku @ (memory - d_t)
        commands[k] = command
        x = phi @ x + gamma @ memory
        memory = np.clip(command, -delta_max, delta_max)
        states[k] = x  # x at t_{k+1}
    return states, commands


@pytest.mark.parametrize("variant", ["paper", "physical"])
def test_bryson_design_meets_the_target_in_an_independent_simulation(digital, data_dir, variant):
    out = digital[("forward", variant, 0.01, "bryson", 1)]
    x_max, delta_max = np.array(out["x_max"]), np.array(out["delta_max"])
    # The weights really are Bryson's: Q = 1/x_max², R = 1/δ_max².
    assert np.allclose(np.array(out["Q_diag"]) * x_max ** 2, 1.0, rtol=1e-14, atol=0)
    assert np.allclose(np.array(out["R_diag"]) * delta_max ** 2, 1.0, rtol=1e-14, atol=0)
    A, B = reference_matrices(data_dir, "forward", variant)
    phi, gamma, _ = van_loan(A, B, np.diag(out["Q_diag"]), np.diag(out["R_diag"]), 0.01)
    K = np.array(out["K"])  # the design under test, in an independent loop
    x_t, d_t = equilibrium(A, B)
    assert np.all(np.abs(d_t) < delta_max), "the trim itself must be inside the travel"
    sigma = noise_std()
    t = 0.01 * np.arange(1, 2001)
    settled = t > 5.0
    for seed in range(1, 6):
        states, commands = simulate(phi, gamma, K, x_t, d_t, delta_max, sigma, seed)
        inside = np.mean(np.all(np.abs(commands) <= delta_max, axis=1))
        assert inside >= 0.99, f"seed {seed}: commands inside ±delta_max {inside:.4f} of the time"
        rms = np.sqrt(np.mean((states[settled, 0] - 10.0) ** 2))
        assert rms <= 0.5, f"seed {seed}: RMS u error after 5 s {rms:.3f} ft/s"
        deviation = np.abs(states[settled] - x_t).max(axis=0)
        assert np.all(deviation <= x_max), f"seed {seed}: max |x - x_ss| after 5 s {deviation} vs x_max {x_max}"

#!/usr/bin/env python3
"""Command-line contracts of `reckon design ...` and of the `--compensator`
specs of `reckon hq` (issue 4): one JSON document with --json, the keys the
issue names, the closed-form values of each design checked against an
independent computation written here (pure Python: matrix exponential by
scaling and squaring, the thesis' equations re-derived), and one error line
naming the field and the value with a non-zero exit on bad input.
Usage: design_contracts.py /path/to/reckon /path/to/data"""
import cmath
import json
import math
import os
import random
import sys
import tempfile

import contract
from contract import failures, fail, run, run_json, expect_error

contract.RECKON = RECKON = sys.argv[1]
DATA = sys.argv[2]  # the repository data folder


def check_close(what, got, want, rtol=1e-9, atol=0.0):
    if got is None or want is None or not abs(got - want) <= max(atol, rtol * max(1.0, abs(want))):
        fail(f"{what}: {got} != {want} (rtol {rtol}, atol {atol})")


def check_same(what, got, want, rtol=1e-9):
    """Equal within rtol, or both null (an undefined criterion output)."""
    if got is None and want is None:
        return
    check_close(what, got, want, rtol=rtol)


def require_keys(what, doc, keys):
    missing = [k for k in keys if k not in doc]
    if missing:
        fail(f"{what} lacks keys {missing}")


# ---------------------------------------------------------------- linear algebra
def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(len(b))) for j in range(len(b[0]))] for i in range(len(a))]


def expm(m):
    """e^M by scaling and squaring with a 30-term Taylor series (small, well
    scaled matrices: error far below the 1e-9 the checks ask for)."""
    n = len(m)
    norm = max(sum(abs(x) for x in row) for row in m)
    s = max(0, int(math.ceil(math.log2(norm))) + 1) if norm > 0 else 0
    a = [[x / 2 ** s for x in row] for row in m]
    result = [[float(i == j) for j in range(n)] for i in range(n)]
    term = [row[:] for row in result]
    for k in range(1, 30):
        term = [[x / k for x in row] for row in matmul(term, a)]
        result = [[result[i][j] + term[i][j] for j in range(n)] for i in range(n)]
    for _ in range(s):
        result = matmul(result, result)
    return result


def van_loan(A, B, tau):
    """phi = e^{A tau}, Gamma = int_0^tau e^{A s} ds B from the block
    exponential of [[A, B], [0, 0]] tau (eq. 4.11-4.12 without A^-1)."""
    n = len(A)
    m = [[(A[i][j] if j < n else B[i][0]) * tau for j in range(n + 1)] if i < n else [0.0] * (n + 1) for i in range(n + 1)]
    e = expm(m)
    return [row[:n] for row in e[:n]], [[e[i][n]] for i in range(n)]


def solve(a, b):
    """Gaussian elimination with partial pivoting, a square, b a vector."""
    n = len(a)
    m = [a[i][:] + [b[i]] for i in range(n)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        for r in range(c + 1, n):
            f = m[r][c] / m[c][c]
            m[r] = [x - f * y for x, y in zip(m[r], m[c])]
    x = [0.0] * n
    for r in reversed(range(n)):
        x[r] = (m[r][n] - sum(m[r][k] * x[k] for k in range(r + 1, n))) / m[r][r]
    return x


def transpose(a):
    return [list(r) for r in zip(*a)]


def inverse_diag(r):
    return [[(1 / r[i][i] if i == j else 0.0) for j in range(len(r))] for i in range(len(r))]


# ---------------------------------------------------------------- reckon design lead-lag
BW_KEYS = ["omega_180_rad_s", "omega_bw_phase_rad_s", "omega_bw_gain_rad_s", "omega_bw_rad_s", "tau_p_s", "level"]
NS_KEYS = ["resonance_db", "compensation_deg", "level", "pilot_gain", "lead_s", "lag_s"]

wc, tau = 3.5, 0.2
doc = run_json("design", "lead-lag", "--delay", str(tau), "--wc", str(wc))
require_keys("design lead-lag", doc, ["method", "wc_rad_s", "delay_s", "K_d", "T_n_s", "T_d_s", "zero_rad_s", "pole_rad_s",
                                      "pole_limit_rad_s", "num", "den", "phase_at_wc_deg", "gain_at_wc"])
if doc:
    # Crane, eq. 2.21-2.24: zero at omega_c; omega_c tau = pi/4 - atan(omega_c T_d); unit gain at omega_c.
    T_d = math.tan(math.pi / 4 - wc * tau) / wc
    check_close("crane T_n", doc["T_n_s"], 1 / wc)
    check_close("crane T_d", doc["T_d_s"], T_d)
    check_close("crane K_d", doc["K_d"], math.sqrt(1 + (wc * T_d) ** 2) / math.sqrt(2))
    check_close("crane pole", doc["pole_rad_s"], -1 / T_d)
    check_close("crane zero", doc["zero_rad_s"], -wc)
    # The printed polynomials, evaluated here at j omega_c: phase omega_c tau, gain 1.
    g = (doc["num"][0] * 1j * wc + doc["num"][1]) / (doc["den"][0] * 1j * wc + doc["den"][1])
    check_close("crane phase at wc = wc tau", cmath.phase(g), wc * tau, atol=1e-12)
    check_close("crane gain at wc", abs(g), 1.0, atol=1e-12)
    check_close("crane phase_at_wc_deg", doc["phase_at_wc_deg"], math.degrees(wc * tau))
    check_close("crane gain_at_wc", doc["gain_at_wc"], 1.0)
    # Below omega_c the lead is less than the delay's lag omega tau (Figures 3.26-3.27: phase error, not an exact cancel).
    g1 = (doc["num"][0] * 1j + doc["num"][1]) / (doc["den"][0] * 1j + doc["den"][1])
    if not cmath.phase(g1) > 0:
        fail("crane gives lead at 1 rad/s")

doc = run_json("design", "lead-lag", "--method", "franklin-powell", "--delay", "0.1", "--wc", "5")
if doc:
    # Eq. 3.1-3.4: phi_max = omega_max tau at omega_max = 1/(T sqrt(alpha)).
    phi = 5 * 0.1
    alpha = (1 - math.sin(phi)) / (1 + math.sin(phi))
    T = 1 / (5 * math.sqrt(alpha))
    check_close("franklin-powell T", doc["T_n_s"], T)
    check_close("franklin-powell alpha T", doc["T_d_s"], alpha * T)
    check_close("franklin-powell K_d = sqrt(alpha)", doc["K_d"], math.sqrt(alpha))
    check_close("franklin-powell maximum lead", math.radians(doc["phase_at_wc_deg"]), phi)
    check_close("franklin-powell gain at omega_max", doc["gain_at_wc"], 1.0)

# With a model: the three loops graded by hq's Bandwidth; the keys, and the baseline delay bookkeeping.
doc = run_json("design", "lead-lag", "--aircraft", "utility-uav", "--delay", "0.2")
require_keys("design lead-lag --aircraft", doc, ["name", "total_delay_s", "compensated", "uncompensated", "delay_free"])
if doc:
    check_close("lead-lag total_delay_s = 0.183 + 0.2", doc["total_delay_s"], 0.383)
    for k in ["compensated", "uncompensated", "delay_free"]:
        require_keys("design lead-lag " + k, doc[k], BW_KEYS)
    # The uncompensated loop is the hq command's loop at the same delay.
    hq = run_json("hq", "bandwidth", "--aircraft", "utility-uav", "--delay", "0.2")
    if hq:
        check_close("lead-lag uncompensated = hq bandwidth", doc["uncompensated"]["omega_bw_rad_s"], hq["points"][0]["omega_bw_rad_s"])
    # --compensator leadlag:... (issue item 6) is the same design seen by the same criterion.
    hq = run_json("hq", "bandwidth", "--aircraft", "utility-uav", "--delay", "0.2", "--compensator", "leadlag:method=crane,wc=3.5,delay=0.2")
    if hq:
        for k in ["omega_bw_phase_rad_s", "omega_bw_gain_rad_s", "omega_180_rad_s", "tau_p_s"]:
            check_close("hq --compensator leadlag " + k + " = design lead-lag", hq["points"][0][k], doc["compensated"][k])
        if hq.get("compensator", "").find("leadlag:") != 0:
            fail(f"hq --compensator leadlag canonical spec {hq.get('compensator')!r}")

expect_error(["design", "lead-lag", "--delay", "0.22", "--wc", "3.5"], "delay", "0.22")  # beyond one stage's lead
expect_error(["design", "lead-lag", "--delay", "0.25", "--wc", "3.5"], "delay", "0.25")  # beyond 45 deg: RHP pole
expect_error(["design", "lead-lag", "--delay", "-0.1"], "--delay", "-0.1")
expect_error(["design", "lead-lag", "--delay", "nan"], "--delay", "'nan' is not a finite number")
expect_error(["design", "lead-lag", "--delay", "0.1", "--method", "lag"], "--method", "lag")
expect_error(["design", "lead-lag", "--delay", "0.1", "--wc", "0"], "wc", "0")
expect_error(["design", "lead-lag", "--delay", "0.1", "--wc", "nan"], "wc", "'nan' is not a finite number")

# ---------------------------------------------------------------- reckon design velocity
d, rate, tuning = 0.05, 30.0, 2.5
doc = run_json("design", "velocity", "--delay", str(d), "--rate", str(rate), "--tuning", str(tuning))
require_keys("design velocity", doc, ["delay_s", "rate_hz", "tuning_hz", "b0", "b1", "b2", "gain_at_tuning",
                                      "phase_at_tuning_deg", "gain_at_nyquist"])
if doc:
    # Eq. 2.25 with V = sU: P(jw) = 1 + jw sum b_k e^{-jkwT}; pure lead e^{jw tau} at w_t (2 equations) and ramps exact (sum b = tau).
    w, T = 2 * math.pi * tuning, 1 / rate
    b = solve([[w * math.sin(k * w * T) for k in range(3)], [w * math.cos(k * w * T) for k in range(3)], [1.0, 1.0, 1.0]],
              [math.cos(w * d) - 1, math.sin(w * d), d])
    for k in range(3):
        check_close(f"velocity b{k}", doc[f"b{k}"], b[k], rtol=1e-9, atol=1e-12)
    p = 1 + 1j * w * sum(doc[f"b{k}"] * cmath.exp(-1j * k * w * T) for k in range(3))
    check_close("velocity gain at tuning", abs(p), 1.0, atol=1e-9)
    check_close("velocity phase at tuning = w_t tau", cmath.phase(p), w * d, atol=1e-9)
    check_close("velocity gain_at_tuning", doc["gain_at_tuning"], 1.0)
    check_close("velocity phase_at_tuning_deg", doc["phase_at_tuning_deg"], math.degrees(w * d))
    wn = math.pi * rate
    pn = 1 + 1j * wn * sum(doc[f"b{k}"] * cmath.exp(-1j * k * wn * T) for k in range(3))
    check_close("velocity gain_at_nyquist", doc["gain_at_nyquist"], abs(pn))
expect_error(["design", "velocity", "--delay", "-1"], "--delay", "-1")
expect_error(["design", "velocity", "--delay", "0.1", "--rate", "0"], "rate", "0")
expect_error(["design", "velocity", "--delay", "0.1", "--rate", "nan"], "rate", "'nan' is not a finite number")

# ---------------------------------------------------------------- reckon design predictor
model = run_json("model", "show", "--aircraft", "utility-uav")
A, B, C = model.get("A"), model.get("B"), model.get("C")
doc = run_json("design", "predictor", "--aircraft", "utility-uav", "--delay", "0.2")
names = doc.get("states", [])
# model show writes NAME_UNIT ("theta_rad"); design predictor the state names.
shown = model.get("states", [])
if len(shown) != len(names) or any(not m.startswith(n + "_") for m, n in zip(shown, names)):
    fail(f"predictor states {names} do not match model show {shown}")
require_keys("design predictor", doc, ["horizon_s", "predict", "integrates", "phi", "gamma", "C_phi", "C_Phi_B_KG", "states",
                                       "name", "delay_s", "total_delay_s", "compensated", "uncompensated", "delay_free"])
if doc and A:
    # Eq. 4.11-4.13 computed here: phi = e^{A tau}, Gamma = Phi B, the gains C phi and C Phi B K_G (B already holds -K_G).
    phi, gamma = van_loan(A, B, 0.2)
    K = [[1.0 if n == "theta" else 0.0 for n in names]]
    check_close("predictor horizon", doc["horizon_s"], 0.2)
    check_close("predictor delay_s", doc["delay_s"], 0.2)
    check_close("predictor total_delay_s", doc["total_delay_s"], 0.383)
    if doc["integrates"] is not False:
        fail("predict=theta does not integrate")
    for i in range(len(A)):
        check_close(f"predictor gamma[{i}]", doc["gamma"][i][0], gamma[i][0], rtol=1e-9, atol=1e-12)
        for j in range(len(A)):
            check_close(f"predictor phi[{i}][{j}]", doc["phi"][i][j], phi[i][j], rtol=1e-9, atol=1e-12)
    kphi = matmul(K, phi)
    for j in range(len(A)):
        check_close(f"predictor C_phi[{j}]", doc["C_phi"][0][j], kphi[0][j], rtol=1e-9, atol=1e-12)
    check_close("predictor C_Phi_B_KG", doc["C_Phi_B_KG"], matmul(K, gamma)[0][0], rtol=1e-9)
    # theta is the model's output here, so K = C (eq. 4.13 as printed).
    check_close("predictor K = C", sum(abs(a - b) for a, b in zip(K[0], C[0])), 0.0, atol=1e-12)
    for k in ["compensated", "uncompensated", "delay_free"]:
        require_keys("design predictor " + k, doc[k], BW_KEYS)
    # Same loop as `hq bandwidth --compensator predictor:delay=0.2` (issue item 6).
    hq = run_json("hq", "bandwidth", "--aircraft", "utility-uav", "--delay", "0.2", "--compensator", "predictor:delay=0.2")
    if hq:
        for k in ["omega_bw_rad_s", "omega_bw_phase_rad_s", "tau_p_s"]:
            check_close("hq --compensator predictor " + k + " = design predictor", hq["points"][0][k], doc["compensated"][k])
    # Compensation restores the delay-free Bandwidth much better than no compensation (the delay lowers omega_BW).
    free, comp, unc = (doc[k]["omega_bw_rad_s"] for k in ["delay_free", "compensated", "uncompensated"])
    if not abs(comp - free) < 0.25 * abs(unc - free):
        fail(f"predictor omega_BW: compensated {comp} not near delay-free {free} (uncompensated {unc})")

doc = run_json("design", "predictor", "--aircraft", "utility-uav", "--delay", "0.1", "--predict", "q", "--include-baseline", "--rate", "30")
if doc and A:
    check_close("predictor --include-baseline horizon = 0.1 + 0.183", doc["horizon_s"], 0.283)
    if doc["integrates"] is not True:
        fail("predict=q integrates the predicted pitch rate")
    phi, gamma = van_loan(A, B, 0.283)
    K = [[1.0 if n == "q" else 0.0 for n in names]]
    check_close("predictor q C_Phi_B_KG", doc["C_Phi_B_KG"], matmul(K, gamma)[0][0], rtol=1e-9, atol=1e-12)
    Ad = expm([[x / 30 for x in row] for row in A])
    check_close("predictor discrete Ad[0][0]", doc["discrete"]["Ad"][0][0], Ad[0][0], rtol=1e-9)
    check_close("predictor discrete rate", doc["discrete"]["rate_hz"], 30.0)

with tempfile.TemporaryDirectory() as tmp:
    def write(name, text):
        return contract.write_file(tmp, name, text)

    # One-state closed form: a = -2: phi = e^{-2 tau}, Gamma = b (1 - e^{-2 tau})/2.
    lag = write("lag.json", json.dumps({"name": "lag", "A": [[-2]], "B": [[3]], "C": [[1]], "D": [[0]], "states": ["theta"],
                                        "delay_s": 0.05}))
    doc = run_json("design", "predictor", "--model", lag, "--delay", "0.3")
    if doc:
        check_close("predictor 1-state phi", doc["phi"][0][0], math.exp(-0.6))
        check_close("predictor 1-state Gamma", doc["gamma"][0][0], 3 * (1 - math.exp(-0.6)) / 2)
        check_close("predictor 1-state total delay", doc["total_delay_s"], 0.35)

    expect_error(["design", "predictor", "--aircraft", "utility-uav", "--delay", "-0.2"], "--delay", "-0.2")
    expect_error(["design", "predictor", "--aircraft", "utility-uav", "--delay", "nan"], "--delay", "'nan' is not a finite number")
    expect_error(["design", "predictor", "--aircraft", "utility-uav", "--delay", "0.1", "--predict", "alpha_dot"], "predict", "alpha_dot")
    expect_error(["design", "predictor", "--aircraft", "utility-uav", "--delay", "0.1", "--predictor-model",
                  os.path.join(tmp, "missing.toml")], "--predictor-model", "missing.toml")
    expect_error(["design", "predictor", "--aircraft", "no-such-plane", "--delay", "0.1"], "no-such-plane")
    expect_error(["design", "predictor", "--delay", "0.1"], "--aircraft")

    # ------------------------------------------------------------ hq --compensator predictor:delay=T,model=FILE
    # The predictor built from a perturbed aircraft file (F-8 landing, Cm_q * 1.2) compensating the nominal
    # aircraft: the same loop as design sensitivity's in-memory Cm_q*1.2 case (checked below), not the nominal.
    # F-8 landing, Category C (2.5 rad/s), 0.1 s: where hq's Neal-Smith grades the compensated loop.
    F8 = ["--aircraft", "f8-dfbw-landing", "--delay", "0.1", "--category", "C"]
    f8 = open(os.path.join(DATA, "aircraft", "f8-dfbw-landing.toml")).read()
    if "Cm_q_per_rad = -6.0" not in f8:
        fail("f8-dfbw-landing.toml: Cm_q_per_rad = -6.0 not found (test needs updating)")
    perturbed = write("f8_cmq_1p2.toml", f8.replace("Cm_q_per_rad = -6.0", "Cm_q_per_rad = -7.2"))
    file_spec = f"predictor:delay=0.1,model={perturbed}"
    file_bw = run_json("hq", "bandwidth", *F8, "--compensator", file_spec)
    file_ns = run_json("hq", "neal-smith", *F8, "--compensator", file_spec)
    nom_bw = run_json("hq", "bandwidth", *F8, "--compensator", "predictor:delay=0.1")
    if file_bw and f"model={perturbed}" not in (file_bw.get("compensator") or ""):
        fail(f"hq --compensator model=FILE canonical spec {file_bw.get('compensator')!r}")

    # ------------------------------------------------------------ reckon design sensitivity
    doc = run_json("design", "sensitivity", *F8)
    require_keys("design sensitivity", doc, ["name", "delay_s", "total_delay_s", "category", "neal_smith_variant", "fractions",
                                             "delay_free", "uncompensated", "nominal", "perturbations", "spread"])
    if doc:
        for k in ["delay_free", "uncompensated", "nominal"]:
            require_keys("sensitivity " + k, doc[k], ["bandwidth", "neal_smith"])
            require_keys("sensitivity " + k + ".bandwidth", doc[k]["bandwidth"], BW_KEYS)
            require_keys("sensitivity " + k + ".neal_smith", doc[k]["neal_smith"], NS_KEYS)
        pert = doc["perturbations"]
        # 4 literal factors x 2, 3 Cm's x 2, Table D.4's 8 combinations, 2 delays.
        groups = [p["group"] for p in pert]
        for g, n in [("literal_factors", 8), ("derivatives", 6), ("table_d4", 8), ("delay", 2)]:
            if groups.count(g) != n:
                fail(f"sensitivity: {groups.count(g)} {g} cases, expected {n}")
        for p in pert:
            require_keys("sensitivity perturbation", p, ["group", "parameter", "factor", "factors", "label", "bandwidth",
                                                         "neal_smith", "compensator", "compensated_delay_s"])
            require_keys("sensitivity perturbation bandwidth", p["bandwidth"], BW_KEYS)
            require_keys("sensitivity perturbation neal_smith", p["neal_smith"], NS_KEYS)
        by_label = {p["label"]: p for p in pert}
        # The references and the nominal loop are the hq commands' loops.
        for key, args in [("delay_free", ["--delay", "0"]), ("uncompensated", ["--delay", "0.1"]),
                          ("nominal", ["--delay", "0.1", "--compensator", "predictor:delay=0.1"])]:
            hb = run_json("hq", "bandwidth", "--aircraft", "f8-dfbw-landing", "--category", "C", *args)
            hn = run_json("hq", "neal-smith", "--aircraft", "f8-dfbw-landing", "--category", "C", *args)
            if hb and hn:
                for k in ["omega_bw_rad_s", "omega_180_rad_s", "tau_p_s", "level"]:
                    check_same(f"sensitivity {key} {k} = hq bandwidth", doc[key]["bandwidth"][k], hb["points"][0][k])
                for k in ["resonance_db", "compensation_deg", "level"]:
                    check_same(f"sensitivity {key} {k} = hq neal-smith", doc[key]["neal_smith"][k], hn["points"][0][k])
        # Table D.5 delay error: the predictor for 0.133 s in a 0.1 s loop.
        hb = run_json("hq", "bandwidth", *F8, "--compensator", "predictor:delay=0.133")
        p = by_label.get("delay*1.33")
        if hb and p:
            check_close("sensitivity delay*1.33 compensated_delay_s", p["compensated_delay_s"], 0.133)
            check_close("sensitivity delay*1.33 = hq --compensator predictor:delay=0.133", p["bandwidth"]["omega_bw_rad_s"],
                        hb["points"][0]["omega_bw_rad_s"])
        elif not p:
            fail(f"sensitivity lacks delay*1.33 ({sorted(by_label)})")
        # The in-memory Cm_q*1.2 predictor = the one read from the perturbed TOML through --compensator model=FILE.
        p = by_label.get("Cm_q*1.2")
        if p and file_bw and file_ns and nom_bw:
            for k in ["omega_bw_rad_s", "omega_bw_phase_rad_s", "tau_p_s"]:
                check_close(f"sensitivity Cm_q*1.2 {k} = model=FILE", p["bandwidth"][k], file_bw["points"][0][k])
            for k in ["resonance_db", "compensation_deg"]:
                check_close(f"sensitivity Cm_q*1.2 {k} = model=FILE", p["neal_smith"][k], file_ns["points"][0][k])
            if abs(file_bw["points"][0]["omega_bw_phase_rad_s"] - nom_bw["points"][0]["omega_bw_phase_rad_s"]) < 1e-6:
                fail("model=FILE (Cm_q*1.2) gives the nominal predictor's loop: the file was not used")
        elif not p:
            fail(f"sensitivity lacks Cm_q*1.2 ({sorted(by_label)})")
        # The spread is the min/max over the perturbations; level changes are counted against nominal (null counts).
        allg = doc["spread"].get("all", {})
        if allg.get("cases") != len(pert):
            fail(f"spread.all.cases {allg.get('cases')} != {len(pert)}")
        for metric in ["bandwidth.omega_bw_rad_s", "bandwidth.tau_p_s", "neal_smith.resonance_db", "neal_smith.compensation_deg"]:
            crit, key = metric.split(".")
            vals = [p[crit][key] for p in pert if p[crit][key] is not None]
            m = allg.get("metrics", {}).get(metric, {})
            if not vals:
                fail(f"spread {metric}: no perturbation graded")
                continue
            check_close(f"spread {metric} min", m.get("min"), min(vals))
            check_close(f"spread {metric} max", m.get("max"), max(vals))
            if m.get("undefined") != len(pert) - len(vals):
                fail(f"spread {metric} undefined {m.get('undefined')} != {len(pert) - len(vals)}")
        for crit in ["bandwidth", "neal_smith"]:
            n = sum(1 for p in pert if p[crit]["level"] != doc["nominal"][crit]["level"])
            if allg.get("level_changes", {}).get(crit) != n:
                fail(f"spread level_changes {crit} {allg.get('level_changes')} != {n}")
        # Section 3.3.3.1, Figures 3.60-3.63 (F-8 SAS landing): "only mildly affected by a very large (+/-50%)
        # perturbation. The handling qualities are still dramatically improved." Measured: every graded
        # model perturbation keeps the Neal-Smith resonance within 0.07 of the uncompensated rise of the
        # nominal (2.68-3.10 dB vs nominal 2.81, uncompensated 7.29) and the Bandwidth Level of none changes.
        nom, unc = doc["nominal"], doc["uncompensated"]
        model_cases = [p for p in pert if p["group"] != "delay"]
        graded = [p for p in model_cases if p["neal_smith"]["resonance_db"] is not None]
        if len(graded) < len(model_cases) - 2:
            fail(f"sensitivity F-8: only {len(graded)} of {len(model_cases)} model perturbations graded by Neal-Smith")
        rise = unc["neal_smith"]["resonance_db"] - nom["neal_smith"]["resonance_db"]
        for p in graded:
            if not abs(p["neal_smith"]["resonance_db"] - nom["neal_smith"]["resonance_db"]) < 0.25 * rise:
                fail(f"sensitivity F-8 {p['label']}: resonance {p['neal_smith']['resonance_db']} not near nominal")
            if p["neal_smith"]["level"] != nom["neal_smith"]["level"]:
                fail(f"sensitivity F-8 {p['label']}: Neal-Smith level {p['neal_smith']['level']} != nominal")
        for p in model_cases:
            if p["bandwidth"]["level"] != nom["bandwidth"]["level"]:
                fail(f"sensitivity F-8 {p['label']}: Bandwidth level {p['bandwidth']['level']} != nominal")

    # Table D.4 / D.5 (the UAV at 100 ms): "the predictor was not appreciably affected by uncertainty in the
    # aerodynamic parameters and time delays tested" (Section 5.3.2). Measured on omega_BW: the Cm combinations
    # stay within 0.18 of the delay's loss of the nominal compensated value, the +/-33% delays keep less
    # than half of the uncompensated loss, and no Bandwidth Level changes.
    doc = run_json("design", "sensitivity", "--aircraft", "utility-uav", "--delay", "0.1")
    if doc:
        nom = doc["nominal"]["bandwidth"]["omega_bw_rad_s"]
        free = doc["delay_free"]["bandwidth"]["omega_bw_rad_s"]
        unc = doc["uncompensated"]["bandwidth"]["omega_bw_rad_s"]
        for p in doc["perturbations"]:
            w = p["bandwidth"]["omega_bw_rad_s"]
            if p["group"] == "table_d4" and not abs(w - nom) < 0.3 * (nom - unc):
                fail(f"sensitivity UAV {p['label']}: omega_BW {w} vs nominal {nom}, uncompensated {unc}")
            if p["group"] == "delay" and not abs(w - free) < 0.5 * (free - unc):
                fail(f"sensitivity UAV {p['label']}: omega_BW {w} vs delay-free {free}, uncompensated {unc}")
        if doc["spread"]["all"]["level_changes"]["bandwidth"] != 0:
            fail(f"sensitivity UAV: Bandwidth level changes {doc['spread']['all']['level_changes']}")

    expect_error(["design", "sensitivity", "--aircraft", "utility-uav", "--delay", "0"], "--delay", "0")
    expect_error(["design", "sensitivity", "--aircraft", "utility-uav", "--delay", "-0.1"], "--delay", "-0.1")
    expect_error(["design", "sensitivity", "--aircraft", "utility-uav", "--delay", "0.1", "--literal-fraction", "1.5"],
                 "--literal-fraction", "1.5")
    expect_error(["design", "sensitivity", "--aircraft", "utility-uav", "--delay", "0.1", "--derivative-fraction", "nan"],
                 "--derivative-fraction", "'nan' is not a finite number")
    expect_error(["design", "sensitivity", "--aircraft", "utility-uav", "--delay", "0.1", "--delay-fraction", "0"],
                 "--delay-fraction", "0")
    expect_error(["design", "sensitivity", "--aircraft", "utility-uav", "--delay", "0.1", "--category", "D"], "--category", "D")
    expect_error(["design", "sensitivity", "--model", lag, "--delay", "0.1"], "--model")

# ---------------------------------------------------------------- reckon design kalman-predictor
doc = run_json("design", "kalman-predictor", "--aircraft", "utility-uav", "--measure", "theta", "--delay", "0.2")
require_keys("design kalman-predictor", doc, ["name", "measure", "delay_s", "total_delay_s", "measured_states", "predictor",
                                              "kalman", "compensated", "uncompensated", "delay_free"])
if doc and "kalman" in doc:
    k = doc["kalman"]
    require_keys("kalman", k, ["A", "B", "G", "C", "Q", "R_rad2", "L", "P", "states"])
    # Eq. 5.9 in its continuous form, checked here: A P + P A' + G Q G' - P C' R^-1 C P = 0, and L = P C' R^-1.
    Ak, G, Ck, Q, R, P, L = (k[x] for x in ["A", "G", "C", "Q", "R_rad2", "P", "L"])
    Ri = inverse_diag(R)
    PCt = matmul(P, transpose(Ck))
    res = [[a + b + c - d for a, b, c, d in zip(r1, r2, r3, r4)]
           for r1, r2, r3, r4 in zip(matmul(Ak, P), matmul(P, transpose(Ak)), matmul(matmul(G, Q), transpose(G)),
                                     matmul(matmul(PCt, Ri), transpose(PCt)))]
    scale = max(abs(x) for row in matmul(matmul(G, Q), transpose(G)) for x in row)
    if max(abs(x) for row in res for x in row) > 1e-8 * scale:
        fail(f"kalman P does not solve eq. 5.9: residual {max(abs(x) for row in res for x in row)} (scale {scale})")
    LL = matmul(PCt, Ri)
    for i in range(len(L)):
        for j in range(len(L[0])):
            check_close(f"kalman L[{i}][{j}] = P C' R^-1", L[i][j], LL[i][j], rtol=1e-8, atol=1e-12)
    # Eq. 5.10-5.11: Q = diag(.01, .01); theta only: R = 1/30 deg^2 in rad^2.
    check_close("kalman Q", Q[0][0], 0.01)
    check_close("kalman R theta", R[0][0], (1 / 30) * (math.pi / 180) ** 2)
    if doc["measured_states"] != ["theta"]:
        fail(f"kalman measured_states {doc['measured_states']}")
    # Same loop as `hq bandwidth --compensator kalman:measure=theta,delay=0.2` (issue item 6).
    hq = run_json("hq", "bandwidth", "--aircraft", "utility-uav", "--delay", "0.2", "--compensator", "kalman:measure=theta,delay=0.2")
    if hq:
        for key in ["omega_bw_rad_s", "tau_p_s"]:
            check_close("hq --compensator kalman " + key + " = design kalman-predictor", hq["points"][0][key], doc["compensated"][key])
        free, comp, unc = (doc[x]["omega_bw_rad_s"] for x in ["delay_free", "compensated", "uncompensated"])
        if not abs(comp - free) < 0.5 * abs(unc - free):
            fail(f"kalman omega_BW: compensated {comp} not near delay-free {free} (uncompensated {unc})")
doc = run_json("design", "kalman-predictor", "--aircraft", "utility-uav", "--measure", "alpha-q", "--delay", "0.1")
if doc:
    if "kalman" in doc:
        fail("alpha-q feedback has no Kalman filter")
    if doc.get("predictor", {}).get("integrates") is not True:
        fail("alpha-q predictor integrates the predicted pitch rate (Section 4.2)")
expect_error(["design", "kalman-predictor", "--aircraft", "utility-uav", "--measure", "gps", "--delay", "0.1"], "gps")
expect_error(["design", "kalman-predictor", "--aircraft", "utility-uav", "--delay", "-0.3"], "--delay", "-0.3")

# ---------------------------------------------------------------- reckon design washout
doc = run_json("design", "washout", "--tau", "1", "--rate", "30")
require_keys("design washout", doc, ["tau_s", "a_rad_s", "K_B", "rate_hz", "frame_s", "A", "A_exact_period"])
if doc:
    # Eq. 4.17: A = e^{-a T}; the thesis' .96754 is the 30 Hz frame as 33 ms.
    check_close("washout A = .96754 (thesis)", doc["A"], 0.96754, atol=5e-6)
    check_close("washout A = e^{-0.033}", doc["A"], math.exp(-0.033))
    check_close("washout A at 1/30 s", doc["A_exact_period"], math.exp(-1 / 30))
    check_close("washout frame", doc["frame_s"], 0.033)
    check_close("washout a", doc["a_rad_s"], 1.0)
    check_close("washout K_B", doc["K_B"], 1.0)
doc = run_json("design", "washout", "--tau", "2.5", "--rate", "50")
if doc:
    check_close("washout A tau 2.5 at 50 Hz", doc["A"], math.exp(-0.02 / 2.5))
expect_error(["design", "washout", "--tau", "0"], "tau", "0")
expect_error(["design", "washout", "--tau", "-1"], "tau", "-1")
expect_error(["design", "washout", "--tau", "nan"], "tau", "'nan' is not a finite number")
expect_error(["design", "washout", "--rate", "0"], "rate", "0")
expect_error(["design", "washout", "--frobnicate", "1"], "--frobnicate")  # unknown option
expect_error(["design", "washout", "--tau", "abc"], "--tau", "abc")  # not a number

# ---------------------------------------------------------------- hq --compensator washout:tau=1
# A washout alone leaves the view unchanged (theta_pred = theta_D): the uncompensated loop exactly.
w = run_json("hq", "neal-smith", "--aircraft", "vra-105", "--delay", "0.2", "--compensator", "washout:tau=1")
u = run_json("hq", "neal-smith", "--aircraft", "vra-105", "--delay", "0.2")
if w and u:
    for k in ["resonance_db", "compensation_deg"]:
        check_close("washout alone = uncompensated " + k, w["points"][0][k], u["points"][0][k], rtol=1e-12)
    if w.get("compensator") != "washout:tau=1":
        fail(f"washout canonical spec {w.get('compensator')!r}")

# ---------------------------------------------------------------- held-out state-space models
# `hq bandwidth --compensator predictor:delay=T` on seeded random pitch models given as state-space JSON
# without state names (predict=theta then predicts the output, eq. 3.8): the phase bandwidth recovers at
# least 70% of what the 0.2 s delay took (measured worst 18%), omega_BW too for zeta_sp >= 0.5 (measured
# worst 11%; a lightly damped short period's gain bandwidth recovers less, docs/compensate.md).
rng = random.Random(4)
with tempfile.TemporaryDirectory() as tmp:
    for i in range(6):
        Za, Mq, Ma, Mde, d0 = rng.uniform(-2, -0.5), rng.uniform(-3, -0.5), rng.uniform(-25, -2), rng.uniform(5, 20), rng.uniform(0, 0.1)
        wn = math.sqrt(Za * Mq - Ma)
        zeta = -(Za + Mq) / (2 * wn)
        path = os.path.join(tmp, f"heldout{i}.json")
        with open(path, "w") as f:
            json.dump({"name": f"heldout{i}", "A": [[Za, 1, 0], [Ma, Mq, 0], [0, 1, 0]], "B": [[0], [Mde], [0]],
                       "C": [[0, 0, 1]], "D": [[0]], "delay_s": d0}, f)
        pts = [run_json("hq", "bandwidth", "--model", path, *a).get("points", [{}])[0]
               for a in (["--delay", "0"], ["--delay", "0.2"], ["--delay", "0.2", "--compensator", "predictor:delay=0.2"])]
        if not all(p.get("omega_bw_phase_rad_s") for p in pts):
            fail(f"heldout{i}: phase bandwidth missing {pts}")
            continue
        f_, u_, c_ = (p["omega_bw_phase_rad_s"] for p in pts)
        if not u_ < 0.92 * f_:
            fail(f"heldout{i}: the 0.2 s delay does not lower omega_BW_phase ({u_} vs {f_})")
        if not abs(c_ - f_) < 0.3 * abs(u_ - f_):
            fail(f"heldout{i}: compensated omega_BW_phase {c_} not near delay-free {f_} (uncompensated {u_})")
        f_, u_, c_ = (p["omega_bw_rad_s"] for p in pts)
        if zeta >= 0.5 and not abs(c_ - f_) < 0.3 * abs(u_ - f_):
            fail(f"heldout{i} (zeta {zeta:.2f}): compensated omega_BW {c_} not near delay-free {f_} (uncompensated {u_})")
        ns = run_json("hq", "neal-smith", "--model", path, "--delay", "0.2", "--compensator", "predictor:delay=0.2")
        p = ns.get("points", [{}])[0]
        if p.get("resonance_db") is None and "resonance_db" not in p.get("reasons", {}):
            fail(f"heldout{i}: Neal-Smith null without a reason")

# Without --json every design command prints readable text, not JSON, with
# the same values (issue 12): "key: value" lines.
for args, line in [(["design", "washout", "--tau", "1", "--rate", "30"], "A: 0.967539"),
                   (["design", "lead-lag", "--delay", "0.1", "--wc", "3.5"], "method: crane"),
                   (["design", "velocity", "--delay", "0.1"], "rate_hz: 30"),
                   (["design", "predictor", "--aircraft", "utility-uav", "--delay", "0.2"], "name: utility-uav"),
                   (["design", "kalman-predictor", "--aircraft", "utility-uav", "--delay", "0.2"], "name: utility-uav")]:
    p = run(*args)
    try:
        json.loads(p.stdout)
        fail(f"{' '.join(args)} without --json printed JSON")
    except json.JSONDecodeError:
        pass
    if line not in p.stdout.splitlines():
        fail(f"{' '.join(args)}: text output lacks the line {line!r}: {p.stdout[:300]!r}")

# Bad spec strings: one line naming the field and the value.
for spec, field, value in [("predictor:delay=-0.2", "compensator.delay", "-0.2"),
                           ("predictor:delay=nan", "compensator.delay", "nan"),
                           ("predictor:delay=0.2,frobnicate=1", "frobnicate", "1"),
                           ("predictor:predict=alpha_dot", "predict", "alpha_dot"),
                           ("leadlag:method=crane,wc=3.5,delay=0.3", "delay", "0.3"),
                           ("leadlag:method=lag", "compensator.method", "lag"),
                           ("kalman:measure=gps", "measure", "gps"),
                           ("washout:tau=0", "compensator.washout", "0"),
                           ("predictor:delay=0.2,model=/no/such/file.toml", "compensator.model", "/no/such/file.toml"),
                           ("teleport:delay=0.2", "compensator", "teleport")]:
    expect_error(["hq", "bandwidth", "--aircraft", "utility-uav", "--delay", "0.2", "--compensator", spec, "--json"], field, value)

contract.finish("design_contracts")

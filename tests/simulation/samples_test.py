#!/usr/bin/env python3
"""fidseek-sim samples prints what figure 2 needs, and the numbers add up.

stochastic: every point's sample count is its fraction of n_s, the counts sum to at most n_s
(the planner drops cells out of reach), each point aims at a cell of the grid anchored at the
printed belief mean, and its count is what the printed belief predicts: n_s times the
Gaussian's mass over that cell (hand-integrated here), within 4 binomial sigmas per cell and a
chi-square bound over all of them.
bayesian: each point's detection probability is p_d times its belief mass (a probability, in
(0, 1]); the probabilities that the plan finds the fiducial at each point, p_d m_k / Z_0, sum
to at most 1 and equal the conditional ones chained by hand (P_k = p_k prod_{j<k} (1 - p_j)).
Both print a symmetric positive definite covariance.
    samples_test.py FIDSEEK_SIM SCENARIO
"""
import json
import math
import subprocess
import sys

sim, scenario = sys.argv[1], sys.argv[2]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def samples(method, fiducial, speed, seed):
    out = subprocess.run([sim, "--scenario", scenario, "samples", "--method", method,
                          "--fiducial", str(fiducial), "--speed", str(speed), "--seed", str(seed)],
                         check=True, capture_output=True, text=True, timeout=60).stdout
    return json.loads(out)


def first_search(method, fiducial, seed):
    """The plan of (fiducial, seed) at 3 cm/s, a case whose approach missed in short.toml; if the
    world changed so that it hits now, the first case after it that searches (each call builds
    the arm's reach: seconds under the sanitizers, so the known case comes first)."""
    cases = [(fiducial, seed)] + [(f, s) for s in range(1, 30) for f in (1, 2, 3)]
    for f, s in cases:
        plan = samples(method, f, 3, s)
        if plan["searched"] and plan["points"]:
            return plan
    raise SystemExit(f"no {method} search planned in 29 seeds")


def close(a, b, margin=1e-15):
    """Equal to the 9 significant digits the JSON carries (%.9g)."""
    return math.isclose(a, b, rel_tol=1e-8, abs_tol=margin)


def spd(c):
    return close(c[0][1], c[1][0]) and c[0][0] > 0 and c[0][0] * c[1][1] - c[0][1] ** 2 > 0


s = first_search("stochastic", 1, 4)
n = s["sample_count"]
pitch = s["grid_pitch_m"]
mean = s["belief"]["mean_m"]
cov = s["belief"]["covariance_m2"]
fid = s["fiducial_world_m"]
counts = [p["samples"] for p in s["points"]]
check(all(close(p["fraction"] * n, p["samples"]) for p in s["points"]),
      "stochastic: a fraction is not its count / n_s")
check(all(c >= 1 for c in counts), "stochastic: a point with no sample")
check(sum(counts) == s["samples_in_points"] <= n,
      f"stochastic: counts sum to {sum(counts)}, more than n_s = {n}")
check(spd(cov), "stochastic: covariance not positive definite")
check(s["belief"]["filter_age_s"] >= 0.0, "stochastic: negative filter age")


def cell_mass(centre):
    """Mass of N(mean, cov) over the square cell of side pitch about centre (W), by a 60 x 60
    midpoint rule: the expected share of the samples (eq. 6) that land in the cell."""
    det = cov[0][0] * cov[1][1] - cov[0][1] * cov[1][0]
    ixx, iyy, ixy = cov[1][1] / det, cov[0][0] / det, -cov[0][1] / det
    k, h, mass = 60, pitch / 60, 0.0
    for a in range(k):
        for b in range(k):
            dx = centre[0] - pitch / 2 + (a + 0.5) * h - mean[0]
            dy = centre[1] - pitch / 2 + (b + 0.5) * h - mean[1]
            q = ixx * dx * dx + 2 * ixy * dx * dy + iyy * dy * dy
            mass += math.exp(-0.5 * q) / (2 * math.pi * math.sqrt(det)) * h * h
    return mass


# The points were laid about the printed mean: world - mean = R(theta) planned for one theta,
# so lengths agree and every point turns by the same angle.
turns = []
for p in s["points"]:
    off = [p["world"][0] - mean[0], p["world"][1] - mean[1]]
    check(close(math.hypot(*off), math.hypot(*p["planned"]), 1e-9),
          f"stochastic: point {p['order']} is not laid about the printed mean")
    if math.hypot(*p["planned"]) > 1e-4:  # the angle of a point near the centre is noise
        turn = math.atan2(off[1], off[0]) - math.atan2(p["planned"][1], p["planned"][0])
        turns.append((turn + math.pi) % (2 * math.pi) - math.pi)
check(max(turns) - min(turns) < 1e-6, "stochastic: the points do not share one heading")

# Each point aims at the base hypothesis c = p_i - R(theta) planned = p_i - (world - mean): a
# cell centre on the grid of pitch gamma anchored at the mean (sec. 2.1.3), whose sample count
# is binomial(n_s, cell mass) under the printed belief.
chi2 = 0.0
for p, c in zip(s["points"], counts):
    centre = [fid[0] - (p["world"][0] - mean[0]), fid[1] - (p["world"][1] - mean[1])]
    index = [(centre[0] - mean[0]) / pitch, (centre[1] - mean[1]) / pitch]
    check(all(abs(i - round(i)) < 1e-6 for i in index),
          f"stochastic: point {p['order']} is not on the grid about the mean: index {index}")
    expected = n * cell_mass(centre)
    sd = math.sqrt(expected * (1 - expected / n))
    check(abs(c - expected) <= 4 * sd + 1,
          f"stochastic: point {p['order']} has {c} samples, the belief expects {expected:.1f}")
    chi2 += (c - expected) ** 2 / max(expected, 1e-9)
dof = len(counts)
check(chi2 <= dof + 5 * math.sqrt(2 * dof) + 5,
      f"stochastic: counts vs the belief's cell masses: chi^2 {chi2:.1f} over {dof} cells")

b = first_search("bayesian", 2, 2)
pd = b["belief_grid"]["detection_probability"]
check(close(b["belief_grid"]["total"], 1.0), "bayesian: the grid is not normalised")
check(spd(b["belief_grid"]["covariance_m2"]), "bayesian: grid covariance not positive definite")
check(spd(b["belief"]["covariance_m2"]), "bayesian: covariance not positive definite")
left = 1.0
found = 0.0
for p in b["points"]:
    check(0.0 < p["belief_mass"] <= 1.0, f"bayesian: point {p['order']} mass {p['belief_mass']}")
    check(close(p["detection_probability"], pd * p["belief_mass"]),
          f"bayesian: point {p['order']}: detection probability is not p_d x mass")
    check(close(p["found_here_probability"], p["detection_probability"] * left),
          f"bayesian: point {p['order']}: found-here probability does not chain")
    found += p["found_here_probability"]
    left *= 1.0 - p["detection_probability"]
check(found <= 1.0 + 1e-8, f"bayesian: the plan finds it with probability {found} > 1")

if failures:
    print("FAIL:\n  " + "\n  ".join(f for f in failures if f), file=sys.stderr)
    sys.exit(1)
print(f"ok: stochastic {len(counts)} points, {sum(counts)} of {n} samples; "
      f"bayesian {len(b['points'])} points, plan success {found:.3f}")

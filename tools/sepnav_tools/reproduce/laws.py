"""Parameters of the paper's analytic laws for the figures, from the model's nominal values (docs/dynamics.md):
2U CubeSat 10 x 10 x 20 cm, 2 kg (J_x = 3.333e-3, J_n = 8.333e-3 kg m^2); stage transverse rates 3 sigma
2.5 deg/s, longitudinal mean 2.5 deg/s. The curves are checked against the analytic moments that
`sepnav dispersion --json` computes (report, Table 2; tests/tools/test_reproduce.py)."""
import math

import numpy as np

from . import stats

NS_MASS_KG, NS_W_M, NS_L_M = 2.0, 0.10, 0.20
JX = NS_MASS_KG * (NS_W_M ** 2 + NS_W_M ** 2) / 12.0
JN = NS_MASS_KG * (NS_W_M ** 2 + NS_L_M ** 2) / 12.0
STAGE_N_3SIGMA_DEG_S = 2.5
STAGE_X_MEAN_DEG_S = 2.5


def rayleigh_s_deg(td_s):
    """s of eq. 4 in degrees: sigma_omega_y^os t_d."""
    return STAGE_N_3SIGMA_DEG_S / 3.0 * td_s


def spin_params(sep3):
    """(c, sigma) of eqs. 6-7 in deg/s: c = K_x/J_n at the mean inertia and stage spin, sigma^2 = stage^2 + sep^2."""
    c = JX * STAGE_X_MEAN_DEG_S / JN
    sigma = math.hypot(STAGE_N_3SIGMA_DEG_S, sep3) / 3.0
    return c, sigma


def spin_curve(key, sep3, xmax, n=400):
    """(x, F) of eq. 6 (alpha_k, deg) or eq. 7 (psi_dot, deg/s)."""
    c, sigma = spin_params(sep3)
    if key == "alpha_k_deg":
        x = np.linspace(0.0, min(90.0, max(xmax, 1.0)), n)
        return x, stats.alpha_k_cdf(np.radians(x), c, sigma)
    if key == "psi_dot_deg_s":
        x = np.linspace(0.0, max(xmax, c * 1.5), n)
        return x, stats.psi_dot_cdf(x, c, sigma)
    raise ValueError(f"no analytic law for {key}")


def spin_moments(sep3):
    """Mean and standard deviation of alpha_k (deg) and psi_dot (deg/s) from eqs. 6-7."""
    c, sigma = spin_params(sep3)
    ak = stats.law_moments(lambda a: stats.alpha_k_cdf(np.radians(a), c, sigma), 0.0, 90.0 - 1e-9)
    pd = stats.law_moments(lambda w: stats.psi_dot_cdf(w, c, sigma), c, c + 14.0 * sigma)
    return {"alpha_k_deg": ak, "psi_dot_deg_s": pd}

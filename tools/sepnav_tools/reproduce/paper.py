"""The paper's published numbers: the ONLY place they live in the reproduction tool.

I. V. Belokonov, A. V. Kramlikh, I. A. Timbai, "Radionavigation of low orbital CubeSat after separation from
Soyuz upper stage: attitude motion influence" (the text copy has no page numbers; references are to the
paper's sections, equations, figures and tables). These values appear in the report only in the "paper"
column; every SepNav value is computed by the model.
"""

# alpha_0 (angle of attack at NS separation, t_d = 20 s): section "INITIAL CONDITIONS OF ANGULAR MOTION",
# the text after Figure 2.
ALPHA0 = {
    "ref": "section INITIAL CONDITIONS, text after Fig. 2 (t_d = 20 s, 10000 experiments)",
    "simulation": {"mean_deg": 20.9, "std_deg": 10.8},
    "formula": {"mean_deg": 20.9, "std_deg": 10.9},  # eqs. (3)-(4)
}

# Table 1: ratio of the maximum aerodynamic moment (dx = 0.1, C_xa = 2.7) to the maximum gravity moment.
TABLE1 = {
    "ref": "Table 1 (section MOMENTS OF THE EXTERNAL FORCES)",
    "altitude_km": [250, 225, 200, 175, 150, 125],
    "night_min": [60, 150, 380, 1370, 5990, 43480],
    "day_max": [340, 530, 900, 1910, 5640, 43190],
}

# Table 2: statistics of alpha_k, psi_dot, phi_dot of the spin-stabilized NS (separation error 3 sigma 3 deg/s
# transverse, 0.6 deg/s longitudinal).
TABLE2 = {
    "ref": "Table 2 (section SPIN-STABILIZED NANOSATELLITE)",
    "simulation": {"alpha_k_deg": (53.6, 15.5), "psi_dot_deg_s": (1.98, 0.71), "phi_dot_deg_s": (1.50, 0.18)},
    "formula": {"alpha_k_deg": (53.5, 15.3), "psi_dot_deg_s": (1.97, 0.71), "phi_dot_deg_s": (1.50, 0.0)},
}

# Probabilities quoted in the text of section RADIONAVIGATION OF NANOSATELLITE, at the largest separation
# error (3 sigma 3 deg/s). The paper does not say which mode (hot/warm/cold) the single numbers belong to;
# the report compares them with the hot mode (the largest of the three) and lists warm and cold beside it.
PROBABILITIES = [
    {"key": "spin_limited", "case": "spin", "problem": "limited", "sep3": 3.0, "value": 0.91, "relation": "=",
     "ref": "text after Fig. 12 (Figs. 11-12)"},
    {"key": "spin_full", "case": "spin", "problem": "full", "sep3": 3.0, "value": 0.77, "relation": "=",
     "ref": "text after Fig. 12 (Figs. 11-12)"},
    {"key": "dx010_limited", "case": "aero_dx010", "problem": "limited", "sep3": 3.0, "value": 0.74, "relation": "=",
     "ref": "text after Fig. 16 (Figs. 13-14): 'both limited and full ... 0.74'"},
    {"key": "dx010_full", "case": "aero_dx010", "problem": "full", "sep3": 3.0, "value": 0.74, "relation": "=",
     "ref": "text after Fig. 16 (Figs. 13-14)"},
    {"key": "dx015_limited", "case": "aero_dx015", "problem": "limited", "sep3": 3.0, "value": 0.82, "relation": ">=",
     "ref": "text after Fig. 16 (Figs. 15-16): 'not less than 0.82'"},
    {"key": "dx015_full", "case": "aero_dx015", "problem": "full", "sep3": 3.0, "value": 0.82, "relation": ">=",
     "ref": "text after Fig. 16 (Figs. 15-16)"},
    {"key": "dx015_at_1", "case": "aero_dx015", "problem": "limited", "sep3": 1.0, "value": 0.95, "relation": "=",
     "ref": "last paragraph before CONCLUSIONS: 'increased up to 0.95' (read as dx = 0.15 at 1 deg/s)"},
]

# Requirement quoted by the paper: dx = 0.1 needs a separation error of at most 1 deg/s for P >= 0.9 over one
# orbital period (last paragraph before CONCLUSIONS).
REQUIREMENTS = [
    {"key": "dx010_req", "case": "aero_dx010", "threshold": 0.9, "value_deg_s": 1.0, "relation": "<=",
     "ref": "last paragraph before CONCLUSIONS: 'has not exceed 1 deg/s ... probability of at least 0.9'"},
]

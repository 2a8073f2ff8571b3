"""docs/reproduction.md from the study's results. Every number in a table is computed here from the runs; the
paper's values come only from paper.py."""

import dataclasses
import math
from typing import NamedTuple

from . import laws, paper, stats, study
from .study import CASES, MODES, PROBLEMS, TTFF_MINUTES, Prob, samples

Z = stats.Z95


class Verdict(NamedTuple):
    prob: Prob
    outcome: str  # inside / below / above the paper's value


@dataclasses.dataclass
class Effect:
    """A sensitivity variant's P (hot, cone) and its paired shift against the base row of its case."""

    table: str
    label: str
    prob: Prob
    delta: float


def f2(x):
    return "-" if x is None else f"{x:.2f}"


def f3(x):
    return "-" if x is None else f"{x:.3f}"


def pci(t):
    """'p [lo, hi]' of a Prob."""
    return f"{t.p:.3f} [{t.lo:.3f}, {t.hi:.3f}]"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def mean_ci(values):
    n = len(values)
    m = sum(values) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    return m, sd, Z * sd / math.sqrt(n), Z * sd / math.sqrt(2 * (n - 1))


def verdict(inside):
    return "within CI" if inside else "**outside CI**"


# ------------------------------------------------------------------------------------------ sections
def initial_conditions(res, figs):
    out = ["## Initial conditions of the angular motion (Figures 2-7, 9-10, Table 2)", ""]
    st = res.dispersion["stage"][20.0]
    a0 = samples(st, "alpha0_deg")
    m, sd, hm, hs = mean_ci(a0)
    js = st.summary
    am, asd = js["alpha0_deg"]["analytic_mean"], js["alpha0_deg"]["analytic_std"]
    p = paper.ALPHA0
    rows = [
        [
            "mean, simulation",
            p["simulation"]["mean_deg"],
            f"{m:.2f} +/- {hm:.2f}",
            f"{m - p['simulation']['mean_deg']:+.2f}",
            verdict(abs(m - p["simulation"]["mean_deg"]) <= hm + 0.05),
            "paper prints 0.1 deg",
        ],
        [
            "std, simulation",
            p["simulation"]["std_deg"],
            f"{sd:.2f} +/- {hs:.2f}",
            f"{sd - p['simulation']['std_deg']:+.2f}",
            verdict(abs(sd - p["simulation"]["std_deg"]) <= hs + 0.05),
            "paper prints 0.1 deg",
        ],
        [
            "mean, eqs. 3-4",
            p["formula"]["mean_deg"],
            f"{am:.2f}",
            f"{am - p['formula']['mean_deg']:+.2f}",
            verdict(abs(am - p["formula"]["mean_deg"]) <= 0.05),
            "closed form",
        ],
        [
            "std, eqs. 3-4",
            p["formula"]["std_deg"],
            f"{asd:.2f}",
            f"{asd - p['formula']['std_deg']:+.2f}",
            verdict(abs(asd - p["formula"]["std_deg"]) <= 0.05),
            "closed form",
        ],
    ]
    out += [
        f"**alpha_0 at t_d = 20 s** ({len(a0)} samples of eq. 1, `sepnav dispersion --case stage`; paper: "
        f"{p['ref']}). SepNav's interval: 95 % of the sample mean / standard deviation.",
        "",
        table(["quantity, deg", "paper", "SepNav", "difference", "agreement", "note"], rows),
        "",
        f"![Fig. 2](figures/{figs['2']}) ![Fig. 3](figures/{figs['3']})",
        "",
    ]
    # Table 2
    sp = res.dispersion["spin"][3.0]
    moms = laws.spin_moments(3.0)
    rows = []
    for key, label in (
        ("alpha_k_deg", "alpha_k, deg"),
        ("psi_dot_deg_s", "psi_dot, deg/s"),
        ("phi_dot_deg_s", "phi_dot, deg/s"),
    ):
        v = samples(sp, key)
        m, sd, hm, hs = mean_ci(v)
        pm, ps = paper.TABLE2["simulation"][key]
        fm, fs = paper.TABLE2["formula"][key]
        am, asd = sp.summary[key]["analytic_mean"], sp.summary[key]["analytic_std"]
        tol = 0.05 if key == "alpha_k_deg" else 0.005  # half of the paper's last printed digit
        rows.append(
            [
                f"{label}: mean, simulation",
                pm,
                f"{m:.3f} +/- {hm:.3f}",
                f"{m - pm:+.3f}",
                verdict(abs(m - pm) <= hm + tol),
            ]
        )
        rows.append(
            [
                f"{label}: std, simulation",
                ps,
                f"{sd:.3f} +/- {hs:.3f}",
                f"{sd - ps:+.3f}",
                verdict(abs(sd - ps) <= hs + tol),
            ]
        )
        rows.append(
            [f"{label}: mean, formulas (6)-(7)", fm, f"{am:.3f}", f"{am - fm:+.3f}", verdict(abs(am - fm) <= tol)]
        )
        rows.append(
            [f"{label}: std, formulas (6)-(7)", fs, f"{asd:.3f}", f"{asd - fs:+.3f}", verdict(abs(asd - fs) <= tol)]
        )
    out += [
        f"**Table 2** ({len(samples(sp, 'alpha_k_deg'))} samples of eq. 5 with the drawn inertia, "
        "`sepnav dispersion --case spin`, separation error 3 sigma 3 / 0.6 deg/s; formulas: the model's "
        "quadratures of eqs. 6-7 at the mean inertia). The tolerance adds half of the paper's last printed digit.",
        "",
        table(["quantity", "paper", "SepNav", "difference", "agreement"], rows),
        "",
    ]
    (ak_mean, ak_sd), (pd_mean, pd_sd) = moms["alpha_k_deg"], moms["psi_dot_deg_s"]
    ck = [f"alpha_k {ak_mean:.3f} / {ak_sd:.3f} deg", f"psi_dot {pd_mean:.4f} / {pd_sd:.4f} deg/s"]
    out += [
        "The analytic curves drawn in Figures 4-7 are eq. 6 and eq. 7 evaluated by this tool (mean / standard "
        f"deviation of the drawn curves: {', '.join(ck)}; compare the formulas rows above). **Eq. 7 as printed "
        "has a sign error** (exponent (K_x^2 - J_n^2 psi_dot^2)/(2 J_n^2 sigma^2) makes F negative for "
        "psi_dot > K_x/J_n); the curve is the normalisable form 1 - exp(-(psi_dot^2 - c^2)/(2 sigma^2)), "
        "psi_dot >= c = K_x/J_n, which SepNav implements (docs/dynamics.md).",
        "",
        f"![Fig. 4](figures/{figs['4']}) ![Fig. 5](figures/{figs['5']})",
        "",
        f"![Fig. 6](figures/{figs['6']}) ![Fig. 7](figures/{figs['7']})",
        "",
    ]

    def alpha_max_cells(disp):
        v = samples(disp, "alpha_max_deg")
        m, sd, _, _ = mean_ci(v)
        above = sum(1 for x in v if x > 90.0)
        lo, hi = stats.wilson(above, len(v))
        return [f"{m:.1f}", f"{sd:.1f}", f"{above / len(v):.3f} [{lo:.3f}, {hi:.3f}]"]

    rows = []
    for case in ("aero_dx010", "aero_dx015"):
        for sep3 in (3.0, 2.0, 1.0, 0.0):
            phys = res.dispersion.get(f"{case}_physical", {}).get(sep3)
            rows.append(
                [CASES[case]["label"], f"{sep3:g} / {0.2 * sep3:.1f}"]
                + alpha_max_cells(res.dispersion[case][sep3])
                + (alpha_max_cells(phys) if phys else ["-", "-", "-"])
            )
    out += [
        "**alpha_max (eq. 10)**, `sepnav dispersion --case aero` (t_d = 15 s, 200 km, night atmosphere at "
        "minimum solar activity). The paper gives only the curves (Figures 9-10), no numbers. alpha_max > 90 "
        "deg leaves no always-visible cone (delta_c < 0). The study's convention for eq. 10 is the paper's "
        '(`[separation] alpha_max_convention = "paper"`, the default): r = 6371 km + 200 km, the inertial '
        "circular speed, the density at exactly 200 km, the flow along the velocity at payload separation held "
        "fixed as eq. 8 assumes. The campaign's cone estimator evaluates eq. 10 through the same code "
        "(`draw_trial`), so this table and the aero probabilities below come from one model "
        "(tests/sim/separation/test_alpha_max_one_convention). 'Physical': the trial's own state at NS "
        "separation (orbit 200 km above the WGS-84 equatorial radius, the density at the ellipsoidal height, "
        "200-213 km along a 51 deg orbit, and the air-relative speed and direction), "
        "`sepnav dispersion --alpha-max-convention physical`; its shift of the aero probabilities is in the "
        "gap table.",
        "",
        table(
            [
                "case",
                "3 sigma, deg/s",
                "paper: mean, deg",
                "std, deg",
                "P(alpha_max > 90 deg)",
                "physical: mean, deg",
                "std, deg",
                "P(alpha_max > 90 deg)",
            ],
            rows,
        ),
        "",
        f"![Fig. 9](figures/{figs['9']}) ![Fig. 10](figures/{figs['10']})",
        "",
    ]
    return out


def table1_section(res):
    t = paper.TABLE1
    out = [
        "## Table 1: aerodynamic over gravity-gradient moment",
        "",
        "`sepnav table1 --atmosphere <family> --json` (dx = 0.1, m_alpha = -0.7, C_x = 2.7). The paper "
        "prints the ratios rounded to tens. Its atmosphere (GOST 25645.101-83) has no public tables: "
        "`implied` is the density SepNav derives *from this table* (docs/dynamics.md), so its agreement is by "
        "construction and checks only the moment formula and the radius; GOST 2004 and NRLMSISE-00 are "
        "independent models.",
        "",
    ]
    rows = []
    for prof, pkey in (("night_min", "night_min"), ("day_max", "day_max")):
        for i, h in enumerate(t["altitude_km"]):
            pv = t[pkey][i]
            cells = [f"{h}", prof.replace("_", " "), pv]
            for fam in ("implied", "gost2004", "nrlmsise00"):
                v = res.table1[fam][prof][i]
                rel = (v - pv) / pv
                cells.append(f"{v:.0f} ({rel:+.1%})")
            iv = res.table1["implied"][prof][i]
            if abs(iv - pv) <= 5.0 + 1e-9:
                cells.append("within rounding")
            elif abs(iv - pv) / pv < 0.005:
                cells.append(
                    f"**outside rounding** ({(iv - pv) / pv:+.1%}): the implied density is stored with 3 "
                    "significant digits (sim/data/atmosphere-limits.csv), a 0.5 % resolution"
                )
            else:
                cells.append(f"**outside rounding** ({(iv - pv) / pv:+.1%})")
            rows.append(cells)
    out += [
        table(
            [
                "altitude, km",
                "atmosphere",
                "paper",
                "SepNav implied",
                "SepNav GOST 2004",
                "SepNav NRLMSISE-00",
                "implied vs paper",
            ],
            rows,
        ),
        "",
    ]
    out += [
        "Reason for the differences of the GOST 2004 and NRLMSISE-00 columns: a different density model "
        "from the paper's GOST 25645.101-83 (not the moment model: the implied column matches).",
        "",
    ]
    return out


def probability_tables(res, figs):
    out = [
        "## Probability of the navigation problem versus separation error (Figures 11-16)",
        "",
        "Cone estimator (the paper's method: docs/campaign.md): per-trial probability with its Wilson 95 % "
        "interval and, in brackets after 'total', the paper's total-probability formula "
        "(sum_i P(A | delta_c^i) P(delta_c^i); spin: P(delta_c) from eq. 6, aero: the trials' empirical "
        "alpha_max). Time-domain estimator (SIL): 6-DOF attitude and orbit, constellations, measurements and "
        "the flight software, scored by the assessor. Hot/warm/cold: the same group continuously visible "
        "for 30/90/180 s within one orbital period.",
        "",
    ]
    for case in CASES:
        grid = res.grid[case]
        sil = res.sil.get(case, {}) if res.sil else {}
        rows = []
        for sep3 in sorted(grid):
            g = grid[sep3]
            for pr in PROBLEMS:
                cells = [f"{sep3:g}", pr]
                for m in MODES:
                    cells.append(f"{pci(g.cone[pr][m])} (total {g.total[pr][m]:.3f})")
                if sep3 in sil:
                    cells += [pci(sil[sep3].sil[pr][m]) for m in ("hot", "cold")]
                else:
                    cells += ["-", "-"]
                rows.append(cells)
        n = grid[min(grid)].trials
        ns = sil[min(sil)].trials if sil else 0
        out += [
            f"### {CASES[case]['label']}",
            "",
            f"Cone: {n} trials per point; SIL: {ns} trials per point (where run).",
            "",
            table(["3 sigma, deg/s", "problem", "cone hot", "cone warm", "cone cold", "SIL hot", "SIL cold"], rows),
            "",
        ]
    out += [
        f"![Fig. 11](figures/{figs['11']}) ![Fig. 12](figures/{figs['12']})",
        "",
        f"![Fig. 13](figures/{figs['13']}) ![Fig. 14b](figures/{figs['14b']})",
        "",
        f"![Fig. 14](figures/{figs['14']})",
        "",
        f"![Fig. 15](figures/{figs['15']}) ![Fig. 16b](figures/{figs['16b']})",
        "",
        f"![Fig. 16](figures/{figs['16']})",
        "",
        "Figures 14 and 16 of the paper plot P(full) against delta_c: here P(full | delta_c) of the largest "
        "separation error's campaign (cone_table.csv) with the empirical P(delta_c) behind it; 14b and 16b "
        "give P(full) against the separation error like Figures 11-13 and 15.",
        "",
    ]
    return out


def estimator_comparison(res):
    if not res.sil:
        return ["## Cone versus time-domain estimator", "", "Not run in this mode (no SIL trials).", ""]
    rows = []
    for case, pts in res.sil.items():
        for sep3 in sorted(pts):
            r = pts[sep3]
            for pr in PROBLEMS:
                cells = [CASES[case]["label"], f"{sep3:g}", pr]
                for m in MODES:
                    c, s = r.cone[pr][m], r.sil[pr][m]
                    cells.append(f"{c.p:.3f} / {s.p:.3f} ({s.p - c.p:+.3f})")
                rows.append(cells)
    n = next(iter(next(iter(res.sil.values())).values())).trials
    return [
        "## Cone versus time-domain estimator (same trials)",
        "",
        f"Both estimators on the same {n} trials per point (`--estimator both`): cone / SIL (SIL - cone). "
        "The cone requires satellites that stay inside the antenna's field during the whole precession; "
        "the receiver needs only 30/90/180 s of continuous tracking, and a satellite outside the "
        "always-visible cone is still seen for part of each precession turn (period about 180 s at "
        "psi_dot ~ 2 deg/s). So the cone is conservative in hot mode and closest to the SIL in cold mode.",
        "",
        table(["case", "3 sigma, deg/s", "problem", "hot cone / SIL", "warm cone / SIL", "cold cone / SIL"], rows),
        "",
    ]


def minutes(p):
    """'m.m [lo, hi]' minutes of a Percentile; 'beyond the window' / '-' for absent values and ends."""
    if p.value is None:
        return "beyond the window"
    end = ["-" if x is None else f"{x / 60.0:.1f}" for x in (p.lo, p.hi)]
    return f"{p.value / 60.0:.1f} [{end[0]}, {end[1]}]"


def first_fix_section(res, figs):
    """Beyond the paper: how long after separation until the first fix, from the SIL (the fsw in the loop)."""
    title = "## Beyond the paper: time to first fix (SIL)"
    if not res.sil:
        return [title, "", "Not run in this mode (no SIL trials).", ""]
    first = next(iter(next(iter(res.sil.values())).values())).first_fix
    within_rows, pct_rows = [], []
    for case, pts in res.sil.items():
        for sep3 in sorted(pts):
            r = pts[sep3]
            ff = r.first_fix
            n = ff.trials
            cells = [CASES[case]["label"], f"{sep3:g}", str(n)]
            for m in TTFF_MINUTES:
                k = ff.count_within("first_fix_full", m * 60.0)
                lo, hi = stats.wilson(k, n)
                cells.append(pci(Prob(k / n, lo, hi)))
            fixed = n - ff.never_fixed["full"]
            lo, hi = stats.wilson(fixed, n)
            cells += [pci(Prob(fixed / n, lo, hi)), pci(r.sil["full"]["hot"])]
            within_rows.append(cells)
            pc = ff.percentiles
            pct_rows.append(
                [
                    CASES[case]["label"],
                    f"{sep3:g}",
                    minutes(pc["first_fix_any"]["p50"]),
                    minutes(pc["first_fix_full"]["p50"]),
                    minutes(pc["first_fix_full"]["p90"]),
                    minutes(pc["first_fix_full"]["p95"]),
                    f"{ff.never_fixed['full']} of {n}",
                ]
            )
    cdf_figs = " ".join(
        f"![time to first fix, {c}](figures/{figs[f'ttff_{c}']})" for c in res.sil if f"ttff_{c}" in figs
    )
    ts = ", ".join(str(m) for m in TTFF_MINUTES)
    return [
        title,
        "",
        "The paper asks whether a fix is possible at some time within an orbit; a mission team also needs to know "
        "how soon after separation it comes. From the same SIL campaigns (the fsw in the loop, valid trials only): "
        f"the time from separation to the first fix within {first.threshold_m:g} m of the truth "
        "(`[sil] first_fix_threshold_m`; trials.csv `sil_first_fix_*_s`, the assessor's rule of "
        "sim/sil/first_fix.hpp), for a full (x, y, z, t) fix and for a fix of either problem. A trial that never "
        "fixes within the window counts as not fixed at every T. P is the fraction of trials whose first full fix "
        "came within T, with its 95 % Wilson interval; beside it the fraction that fixed at all within the window "
        "and the orbit-wide P(full, hot) of the paper's question (the same trials).",
        "",
        f"P(first full fix within T minutes), T = {ts}:",
        "",
        table(
            ["case", "3 sigma, deg/s", "trials"]
            + [f"T = {m} min" for m in TTFF_MINUTES]
            + ["full fix within the window", "P(full, hot), orbit (SIL)"],
            within_rows,
        ),
        "",
        "Percentiles in minutes with 95 % order-statistic intervals (summary.json `estimators.sil.first_fix`; "
        "'beyond the window' where the percentile falls among the trials that never fixed, '-' an end the sample "
        "cannot bound). The campaigns stop a trial once its outcomes are decided (docs/campaign.md, \"Early stop\"), "
        "so the longest outage after the first fix is not reported here: it needs whole windows "
        "(`sepnav campaign --full-window`, summary.json `estimators.sil.first_fix.longest_outage_*`):",
        "",
        table(
            [
                "case",
                "3 sigma, deg/s",
                "first fix (either), median",
                "first full fix, median",
                "90th",
                "95th",
                "never full",
            ],
            pct_rows,
        ),
        "",
        cdf_figs,
        "",
        f"![P(first full fix within T)](figures/{figs['ttff_within']})",
        "",
    ]


def requirement_rows(res, est="cone", src=None):
    rows = []
    if src is None:
        src = res.grid if est == "cone" else res.sil
    for case in CASES:
        grid = src.get(case, {})
        xs = sorted(grid)
        if len(xs) < 2:
            continue
        for pr in PROBLEMS:
            for m in MODES:
                cells = [CASES[case]["label"], pr, m]
                for th in (0.9, 0.95):
                    p = [getattr(grid[x], est)[pr][m].p for x in xs]
                    lo = [getattr(grid[x], est)[pr][m].lo for x in xs]
                    hi = [getattr(grid[x], est)[pr][m].hi for x in xs]
                    cells.append(format_requirement(stats.requirement(xs, p, lo, hi, th)))
                rows.append(cells)
    return rows


def format_requirement(r):
    a, b = r["range"]
    sa, sb = r["range_status"]
    if r["status"] == "below_grid" and sb == "below_grid":
        return "none (whole CI below at 0 deg/s)"
    if r["status"] == "above_grid" and sa == "above_grid":
        return f"> {r['value']:g} (whole CI above on the grid)"

    def edge(x, s):
        return "none" if s == "below_grid" else (f">{x:g}" if s == "above_grid" else f"{x:.2f}")

    if r["status"] == "below_grid":
        v = "none"
    elif r["status"] == "above_grid":
        v = f"> {r['value']:g}"
    else:
        v = f"{r['value']:.2f}"
    return f"{v} [{edge(a, sa)}, {edge(b, sb)}]{'' if r['resolved'] else ' unresolved'}"


def requirement_section(res):
    xs = sorted(next(iter(res.grid.values())))
    return (
        [
            "## Requirement: largest separation error for P >= 0.9 and P >= 0.95",
            "",
            f"Cone estimator, per-trial probability, one orbital period. Grid of separation errors (3 sigma "
            f"transverse, longitudinal 0.2 x): {', '.join(f'{x:g}' for x in xs)} deg/s. The bound is "
            "interpolated linearly between the last grid point with P at or above the threshold and the first "
            "below it (bracketed by those two points); in brackets the same crossing of the Wilson interval's "
            "lower and upper edges. 'unresolved': the two edges do not fall within one grid step of each other "
            "(more trials needed), or one is off the grid.",
            "",
            table(
                ["case", "problem", "mode", "P >= 0.9: 3 sigma, deg/s", "P >= 0.95: 3 sigma, deg/s"],
                requirement_rows(res),
            ),
            "",
        ]
        + alm_requirement(res)
        + sil_requirement(res)
    )


def alm_requirement(res):
    if not res.grid_alm:
        return []
    n = next(iter(next(iter(res.grid_alm.values())).values())).trials
    return [
        "The same with the real constellation (cone estimator, GPS 31 from the 2012 almanac + GLONASS 24 "
        f"nominal, {n} trials per point):",
        "",
        table(
            ["case", "problem", "mode", "P >= 0.9: 3 sigma, deg/s", "P >= 0.95: 3 sigma, deg/s"],
            requirement_rows(res, "cone", res.grid_alm),
        ),
        "",
    ]


def sil_requirement(res):
    rows = requirement_rows(res, "sil") if res.sil else []
    if not rows:
        return []
    xs = sorted(next(iter(res.sil.values())))
    n = next(iter(next(iter(res.sil.values())).values())).trials
    return [
        "The same from the time-domain estimator (SIL, the real receiver's rule; grid "
        f"{', '.join(f'{x:g}' for x in xs)} deg/s, {n} trials per point, so the intervals are wide):",
        "",
        table(["case", "problem", "mode", "P >= 0.9: 3 sigma, deg/s", "P >= 0.95: 3 sigma, deg/s"], rows),
        "",
    ]


def _modes(pr_prob):
    """'hot / warm / cold' probabilities of one problem, three decimals."""
    return " / ".join(f"{pr_prob[m].p:.3f}" for m in MODES)


def multi_gnss_section(res):
    """Beyond the paper (issue 16): the central table for the receiver a team flies now, per constellation set."""
    title = "## Beyond the paper: GPS, GPS + GLONASS, GPS + Galileo and all four systems"
    if not res.gnss:
        return [title, "", "Not run in this mode.", ""]
    sets = [s for s in study.GNSS_SETS if s == "gps+glonass" or s in res.gnss]

    def cone_of(systems):
        return res.grid if systems == "gps+glonass" else res.gnss[systems]["cone"]

    def sil_of(systems):
        return (res.sil or {}) if systems == "gps+glonass" else res.gnss[systems]["sil"]

    n_cone = next(iter(next(iter(next(iter(res.gnss.values()))["cone"].values())).values())).trials
    out = [
        title,
        "",
        "The same trials (separation draws and constellation epochs: the GNSS side draws from its own streams) "
        "seen by a receiver of each constellation set ([gnss] systems): Galileo nominal Walker 24/3/1, BeiDou-3 "
        "24 MEO + 3 IGSO + 3 GEO, E1 and B1I link budgets, per-trial GGTO and BDT-GPST broadcast to the fsw "
        f"(docs/gnss-sim.md). Cone estimator {n_cone} trials per point for the new sets (the GPS + GLONASS "
        f"column is the main grid's, {res.plan.cone_trials}); each cell is P hot / warm / cold.",
        "",
    ]
    for case in CASES:
        rows = []
        for sep3 in sorted(res.grid[case]):
            for pr in PROBLEMS:
                cells = [f"{sep3:g}", pr]
                for systems in sets:
                    g = cone_of(systems).get(case, {}).get(sep3)
                    cells.append(_modes(g.cone[pr]) if g else "-")
                rows.append(cells)
        out += [
            f"### {CASES[case]['label']}: cone estimator",
            "",
            table(["3 sigma, deg/s", "problem"] + [study.GNSS_LABELS[x] for x in sets], rows),
            "",
        ]
        sil_rows = []
        for sep3 in sorted((res.sil or {}).get(case, {})):
            for pr in PROBLEMS:
                cells = [f"{sep3:g}", pr]
                any_cell = False
                for systems in sets:
                    g = sil_of(systems).get(case, {}).get(sep3)
                    cells.append(_modes(g.sil[pr]) if g and g.sil else "-")
                    any_cell |= bool(g and g.sil)
                if any_cell:
                    sil_rows.append(cells)
        if sil_rows:
            out += [
                f"{CASES[case]['label']}: time-domain estimator (SIL, the fsw in the loop), P hot / warm / cold:",
                "",
                table(["3 sigma, deg/s", "problem"] + [study.GNSS_LABELS[x] for x in sets], sil_rows),
                "",
            ]
    req_rows = []
    for systems in sets:
        for row in requirement_rows(res, "cone", cone_of(systems)):
            req_rows.append([study.GNSS_LABELS[systems]] + row)
    out += [
        "Requirement per constellation set (cone estimator; the rule of the requirement section): the largest "
        "separation error for P >= 0.9 and P >= 0.95.",
        "",
        table(["systems", "case", "problem", "mode", "P >= 0.9: 3 sigma, deg/s", "P >= 0.95: 3 sigma, deg/s"],
              req_rows),
        "",
    ]
    ttff = []
    for systems in sets:
        for case, pts in sil_of(systems).items():
            for sep3 in sorted(pts):
                ff = pts[sep3].first_fix
                if ff is None:
                    continue
                pc = ff.percentiles
                ttff.append(
                    [
                        study.GNSS_LABELS[systems],
                        CASES[case]["label"],
                        f"{sep3:g}",
                        str(ff.trials),
                        minutes(pc["first_fix_full"]["p50"]),
                        minutes(pc["first_fix_full"]["p90"]),
                        f"{ff.never_fixed['full']} of {ff.trials}",
                    ]
                )
    if ttff:
        out += [
            "Time to the first full fix within the first-fix threshold (SIL), minutes after separation, median "
            "and 90th percentile with their 95 % intervals:",
            "",
            table(["systems", "case", "3 sigma, deg/s", "trials", "median", "p90", "never fixed"], ttff),
            "",
        ]
    return out


def base_row(rows, case):
    for r in rows:
        if r.case == case and r.base:
            return r
    return None


def sensitivity_section(res):
    if not res.sens:
        return ["## Sensitivity", "", "Not run in this mode.", ""]
    titles = {
        "atmosphere": "Atmosphere model (aero cases)",
        "antenna": "Antenna pattern",
        "constellation": "Constellation",
        "margin": "Earth-occultation margin above the ellipsoid",
        "window": "Trial window",
        "axis": "Cone axis placement (aero cases)",
        "combined": "Combined: real constellation and patch antenna",
        "earth": "Earth blockage (the paper's cone alone: no Earth)",
        "convention": "alpha_max convention of eq. 10 (aero cases)",
        "readings": "The paper's readings together (no Earth blockage with the others)",
    }
    n = res.plan.sens_trials
    out = [
        "## Sensitivity of the answers (largest separation error, 3 sigma 3 / 0.6 deg/s)",
        "",
        f"Cone estimator, {n} trials per row (seed {res.seed}; the base rows are the same scenarios as the "
        "grid's last point with fewer trials). Delta: against the base row of the same case; the base rows "
        "share trials' draws with the variants (same seed), so the delta is a paired difference.",
        "",
    ]
    for key, rows in res.sens.items():
        trs = []
        for r in rows:
            b = base_row(rows, r.case)
            cells = [CASES[r.case]["label"], r.label]
            for pr in PROBLEMS:
                for m in ("hot", "cold"):
                    t = r.result.cone[pr][m]
                    d = t.p - b.result.cone[pr][m].p if b else float("nan")
                    cells.append(f"{pci(t)} ({d:+.3f})" if not r.base else pci(t))
            trs.append(cells)
        out += [
            f"### {titles.get(key, key)}",
            "",
            table(["case", "variant", "limited hot", "limited cold", "full hot", "full cold"], trs),
            "",
        ]
    return out


def paper_comparison(res):
    """The headline table: every published probability and requirement beside SepNav's value."""
    rows = []
    for item in paper.PROBABILITIES:
        case, pr, sep3 = item["case"], item["problem"], item["sep3"]
        g = res.grid[case].get(sep3)
        if g is None:
            rows.append(
                [
                    f"{CASES[case]['label']}, {pr}, 3 sigma {sep3:g} deg/s ({item['ref']})",
                    f"{item['relation']} {item['value']}",
                    "not on this plan's grid",
                    "-",
                    "-",
                    "-",
                    "-",
                    "-",
                ]
            )
            continue
        hot = g.cone[pr]["hot"]
        sil = res.sil.get(case, {}).get(sep3) if res.sil else None
        silv = pci(sil.sil[pr]["hot"]) if sil else "-"
        inside = stats.agrees(hot.p, hot.lo, hot.hi, item["value"], item["relation"])
        diff = hot.p - item["value"]
        reason = "" if inside else gap_reason(res, item, hot)
        rows.append(
            [
                f"{CASES[case]['label']}, {pr}, 3 sigma {sep3:g} deg/s ({item['ref']})",
                f"{item['relation'] if item['relation'] != '=' else ''}{item['value']}",
                pci(hot),
                f"{g.total[pr]['hot']:.3f}",
                f"{g.cone[pr]['warm'].p:.3f} / {g.cone[pr]['cold'].p:.3f}",
                silv,
                f"{diff:+.3f} {verdict(inside)}",
                reason or "-",
            ]
        )
    for item in paper.REQUIREMENTS:
        grid = res.grid[item["case"]]
        xs = sorted(grid)
        cells = []
        for pr in PROBLEMS:
            p = [grid[x].cone[pr]["hot"].p for x in xs]
            lo = [grid[x].cone[pr]["hot"].lo for x in xs]
            hi = [grid[x].cone[pr]["hot"].hi for x in xs]
            r = stats.requirement(xs, p, lo, hi, item["threshold"])
            cells.append((pr, r))
        lim = next(r for pr, r in cells if pr == "limited")
        a, b = lim["range"]
        lo_status, _ = lim["range_status"]
        inside = (
            lo_status != "below_grid"
            and a is not None
            and b is not None
            and min(a, b) - 1e-9 <= item["value_deg_s"] <= max(a, b) + 1e-9
        )
        txt = "; ".join(f"{pr} {format_requirement(r)}" for pr, r in cells)
        reason = "" if inside else req_reason(res, item, lim)
        rows.append(
            [
                f"{CASES[item['case']]['label']}: separation error for P >= {item['threshold']} (hot) ({item['ref']})",
                f"<= {item['value_deg_s']} deg/s",
                txt,
                "-",
                "-",
                "-",
                "agrees" if inside else "**differs**",
                reason or "-",
            ]
        )
    return [
        "## SepNav beside every published number",
        "",
        "Probabilities: SepNav's cone estimator (the paper's method), hot mode, with its Wilson 95 % interval; "
        "'total': the paper's total-probability formula on the same trials; SIL: the time-domain estimator. "
        "The paper does not state the mode of its single numbers; hot (the largest) is compared, warm / cold "
        "listed. Agreement: the paper's value inside SepNav's interval (for '>=': the interval reaches it). "
        "Initial conditions and Table 1: sections below.",
        "",
        table(
            [
                "published number",
                "paper",
                "SepNav cone, hot",
                "total",
                "warm / cold",
                "SIL hot",
                "difference",
                "reason for a difference beyond the interval",
            ],
            rows,
        ),
        "",
    ]


def sens_effects(res, case, pr):
    """[(table, label, p, lo, hi, delta)] of the sensitivity variants of a case, largest |delta| first."""
    eff = []
    for key, rows in (res.sens or {}).items():
        b = base_row(rows, case)
        if b is None:
            continue
        for r in rows:
            if r.case != case or r.base:
                continue
            t = r.result.cone[pr]["hot"]
            eff.append(Effect(key, r.label, t, t.p - b.result.cone[pr]["hot"].p))
    return sorted(eff, key=lambda e: -abs(e.delta))


def gap_reason(res, item, hot):
    case, pr = item["case"], item["problem"]
    eff = sens_effects(res, case, pr)
    parts = []
    sil = res.sil.get(case, {}).get(item["sep3"]) if res.sil else None
    if sil:
        s, sc = sil.sil[pr]["hot"], sil.sil[pr]["cold"]
        between = hot.p < item["value"] <= s.hi
        parts.append(
            f"the time-domain receiver (SIL, {sil.trials} trials) gives {s.p:.2f} hot / {sc.p:.2f} "
            "cold: the cone's rule (satellites inside the antenna field during the whole precession) is "
            "conservative against a receiver that needs only 30-180 s of tracking"
            + ("; the paper's value lies between the two estimators" if between else "")
        )
    at = "" if item["sep3"] == 3.0 else " (sensitivity runs are at 3 deg/s)"
    closers = [e for e in eff if stats.agrees(e.prob.p, e.prob.lo, e.prob.hi, item["value"], item["relation"])]
    big = [e for e in eff if e.delta > (hot.hi - hot.lo)]
    if big:
        parts.append(
            f"variants that raise P (hot, delta){at}: " + ", ".join(f"{e.label} {e.delta:+.2f}" for e in big[:4])
        )
    overs = [e for e in eff if e.prob.lo > item["value"] and e not in closers]
    if closers:
        parts.append("variants whose interval holds the paper's value: " + ", ".join(e.label for e in closers[:3]))
    elif eff:
        parts.append("no sensitivity variant's interval holds the paper's value")
    if overs:
        parts.append("variants that overshoot it: " + ", ".join(f"{e.label} ({e.prob.p:.3f})" for e in overs[:3]))
    if not parts:
        parts.append("not separated in this mode (no sensitivity or SIL runs)")
    return "; ".join(parts)


def req_reason(res, item, r):
    case = item["case"]
    grid = res.grid[case]
    p0 = grid[min(grid)].cone["limited"]["hot"]
    p1 = grid.get(item["value_deg_s"])
    txt = (
        f"SepNav's cone P(limited, hot) is {p0.p:.3f} [{p0.lo:.3f}, {p0.hi:.3f}] even with an ideal separation "
        "system (0 deg/s: the stage's own 2.5 deg/s 3 sigma tip-off remains)"
    )
    if p1:
        txt += f" and {p1.cone['limited']['hot'].p:.3f} at {item['value_deg_s']:g} deg/s"
    txt += (
        ": the cone's probability level is lower throughout (the same gap as at 3 deg/s, rows above), "
        "so no separation error reaches 0.9 with it; with the SIL see the requirement section"
    )
    return txt


def footer(res, total_s, machine, date):
    rows = [[st.label, f"{st.wall_s:.1f}", f"{st.cost_s:.1f}"] for st in res.steps]
    rows.append(["report and figures", f"{res.render_s:.1f}", f"{res.render_s:.1f}"])
    unique = {}
    for run in res.runs:
        unique.setdefault(run.name, run)
    computed = sum(1 for run in unique.values() if not run.cached)
    compute = sum(run.seconds for run in unique.values()) + res.render_s
    # The cache is keyed by the scenario text, trials, seed, estimator and the sepnav binary's bytes, so every run
    # comes from this build; the versions the summaries record are named all the same (a check, and a record).
    versions = {}
    for group in (res.grid, res.sil, res.grid_alm, res.grid_noblock):
        for pts in (group or {}).values():
            for r in pts.values():
                versions[r.code_version] = versions.get(r.code_version, 0) + 1
    for sets in (res.gnss or {}).values():
        for group in sets.values():
            for pts in group.values():
                for r in pts.values():
                    versions[r.code_version] = versions.get(r.code_version, 0) + 1
    mixed = ", ".join(f"{v} ({n} campaigns)" for v, n in sorted(versions.items()))
    return [
        "## Run",
        "",
        f"Generated by `make reproduce` (`python -m sepnav_tools.reproduce`, plan '{res.plan.name}'), "
        f"seed {res.seed}, `--jobs {res.jobs}`; {len(unique)} sepnav runs, {computed} computed by this "
        f"invocation, the others taken from the cache (build/reproduce/runs). Source tree: "
        f"{res.tool_version}; sepnav's own code version (stamped when it was built): "
        f"{res.version}; the grid and multi-GNSS campaigns by the version that computed them: {mixed or '-'}. "
        f"Machine: {machine}. Date: {date}.",
        "",
        table(["step", "wall time of this invocation, s", "wall time from an empty cache, s"], rows),
        "",
        f"Total wall time of this invocation: {total_s:.1f} s ({total_s / 60:.1f} min). From an empty cache "
        f"(the sum of the wall times the runs took when they were computed, plus the report): {compute:.0f} s "
        f"({compute / 60:.1f} min).",
        "",
    ]


def render(res, figs, total_s, machine, date):
    plan = res.plan
    head = [
        "# Reproduction of Belokonov, Kramlikh, Timbai: radionavigation of a CubeSat after separation "
        "from the Soyuz upper stage",
        "",
        "Generated by `make reproduce` from the model; do not edit by hand (every table is produced by "
        "tools/sepnav_tools/reproduce; the paper's values come from its `paper.py`, with section, figure or "
        "table references).",
        "",
        f"Plan '{plan.name}': cone estimator {plan.cone_trials} trials per separation-error point "
        f"({', '.join(f'{x:g}' for x in plan.grid)} deg/s 3 sigma), time-domain (SIL) {plan.sil_trials} trials "
        f"at {', '.join(f'{x:g}' for x in plan.sil_grid) or 'no'} deg/s, dispersion {plan.dispersion_samples} "
        f"samples, sensitivity {plan.sens_trials} trials per row; seed {res.seed}.",
        "",
    ]
    body = (
        paper_comparison(res)
        + gap_summary(res)
        + initial_conditions(res, figs)
        + table1_section(res)
        + probability_tables(res, figs)
        + estimator_comparison(res)
        + requirement_section(res)
        + sensitivity_section(res)
        + first_fix_section(res, figs)
        + multi_gnss_section(res)
    )
    return "\n".join(head + body + footer(res, total_s, machine, date))


CANDIDATES = [  # (sensitivity table, variant label prefix, what it tests)
    ("earth", "no Earth", "Earth blockage: none (a satellite inside the cone counts even through the Earth)"),
    (
        "convention",
        "physical",
        "alpha_max convention: physical (air-relative, ellipsoidal height) instead of the paper's",
    ),
    ("readings", "no Earth blockage + GPS 31", "no Earth blockage and the GPS 31 almanac together"),
    ("constellation", "GPS 31 almanac (week 683, 2012) + GLONASS", "constellation size: the ~31 GPS that flew"),
    ("antenna", "patch", "antenna limit: 100 deg patch instead of the 90 deg hemisphere"),
    ("axis", "momentum", "cone axis placement: about K (alpha_k) instead of the velocity (alpha_max)"),
    ("atmosphere", "gost2004", "atmosphere: GOST 2004 night minimum instead of the Table 1 density"),
    ("margin", "0 km", "Earth-occultation margin 0 km instead of 50 km"),
    ("window", "two", "window of two orbits instead of one"),
    ("combined", "GPS 31", "almanac and patch antenna together"),
]


def candidate_table(res):
    """Each candidate reason's shift of P (hot) at the largest error, beside the gap it would have to close."""
    cols = [(c, pr) for c in CASES for pr in PROBLEMS]
    header = ["candidate"] + [f"{c} {pr}" for c, pr in cols]
    gap = ["gap: paper - SepNav cone"]
    for c, pr in cols:
        item = next(
            (i for i in paper.PROBABILITIES if i["case"] == c and i["problem"] == pr and i["sep3"] == 3.0), None
        )
        g = res.grid[c].get(3.0)
        gap.append(f"{item['value'] - g.cone[pr]['hot'].p:+.3f}" if item and g else "-")
    rows = [gap]
    for table_key, prefix, what in CANDIDATES:
        trs = res.sens.get(table_key, [])
        row = [what]
        for c, pr in cols:
            b = base_row(trs, c)
            v = next((r for r in trs if r.case == c and not r.base and r.label.startswith(prefix)), None)
            if b is None or v is None:
                row.append("-")
                continue
            t, tb = v.result.cone[pr]["hot"], b.result.cone[pr]["hot"]
            row.append(f"{t.p - tb.p:+.3f}")
        rows.append(row)
    sil = []
    for c, pr in cols:
        r = res.sil.get(c, {}).get(3.0) if res.sil else None
        sil.append(
            f"{r.sil[pr]['hot'].p - r.cone[pr]['hot'].p:+.3f} / {r.sil[pr]['cold'].p - r.cone[pr]['cold'].p:+.3f}"
            if r
            else "-"
        )
    rows.append(["estimator: time-domain SIL instead of the cone (hot / cold, same trials)"] + sil)
    return table(header, rows)


def between_text(res):
    """Where the paper's probabilities sit against the two estimators (hot mode), counted from the runs."""
    inside, total = [], 0
    for item in paper.PROBABILITIES:
        r = res.sil.get(item["case"], {}).get(item["sep3"]) if res.sil else None
        if r is None:
            continue
        total += 1
        c, sv = r.cone[item["problem"]]["hot"], r.sil[item["problem"]]["hot"]
        if c.p <= item["value"] <= sv.hi:
            inside.append(item["key"])
    if total == 0:
        return "the time-domain estimator was not run at the paper's points in this plan."
    return (
        f"of the {total} published probabilities at points where the SIL ran, {len(inside)} lie between the "
        "cone's value and the SIL's upper interval edge (hot mode): the paper's method as SepNav reads it is "
        "stricter than a real receiver, which needs only 30-180 s of tracking."
    )


def reading_outcome(prob, item):
    """'inside' when the paper's value is in the interval (for '>=': reached), else 'below' or 'above'."""
    if stats.agrees(prob.p, prob.lo, prob.hi, item["value"], item["relation"]):
        return "inside"
    return "below" if prob.hi < item["value"] else "above"


def readings_section(res):
    """Which readings of the paper, alone or together, bring SepNav's cone values inside the published ones, and
    which published number still differs, from the no-Earth grid and the sensitivity runs."""
    if not res.grid_noblock:
        return []
    nob_n = next(iter(next(iter(res.grid_noblock.values())).values())).trials
    readings = {}  # label -> {item key: (Prob, outcome)}
    rows = []
    for item in paper.PROBABILITIES:
        case, pr, sep3 = item["case"], item["problem"], item["sep3"]
        base = res.grid[case].get(sep3)
        nob = res.grid_noblock.get(case, {}).get(sep3)
        if base is None or nob is None:
            continue
        cands = [("physical model (base)", base.cone[pr]["hot"]), ("no Earth blockage", nob.cone[pr]["hot"])]
        if sep3 == max(res.grid[case]):
            for r in res.sens.get("readings", []):
                if r.case == case and not r.base:
                    cands.append((r.label, r.result.cone[pr]["hot"]))
        cells = [
            f"{CASES[case]['label']}, {pr}, 3 sigma {sep3:g} deg/s",
            f"{item['relation'] if item['relation'] != '=' else ''}{item['value']}",
        ]
        for label, prob in cands:
            out = reading_outcome(prob, item)
            readings.setdefault(label, {})[item["key"]] = Verdict(prob, out)
        for _label, prob in cands[:2]:
            cells.append(f"{pci(prob)} {reading_outcome(prob, item)}")
        extra = [f"{label}: {prob.p:.3f} {reading_outcome(prob, item)}" for label, prob in cands[2:]]
        cells.append("; ".join(extra) or "-")
        rows.append(cells)
    total = len(rows)
    lines = []
    for label, per in readings.items():
        inside = [k for k, v in per.items() if v.outcome == "inside"]
        below = [k for k, v in per.items() if v.outcome == "below"]
        above = [k for k, v in per.items() if v.outcome == "above"]
        if len(per) < total:
            scope = f" (of the {len(per)} published numbers at 3 deg/s where it ran)"
        else:
            scope = ""
        lines.append(
            f"- *{label}*{scope}: {len(inside)} of {len(per)} inside"
            + (f" ({', '.join(inside)})" if inside else "")
            + (f"; still below: {', '.join(below)}" if below else "")
            + (f"; above: {', '.join(above)}" if above else "")
            + "."
        )
    # The published numbers that no reading brings inside, with the nearest value any reading gives.
    stubborn = []
    for item in paper.PROBABILITIES:
        got = {label: per[item["key"]] for label, per in readings.items() if item["key"] in per}
        if not got or any(v.outcome == "inside" for v in got.values()):
            continue
        label = min(got, key=lambda lab: abs(got[lab].prob.p - item["value"]))
        stubborn.append(
            f"{item['key']} (paper {item['relation'] if item['relation'] != '=' else ''}{item['value']}: "
            f"nearest {got[label].prob.p:.3f} with '{label}', {got[label].outcome})"
        )
    req_lines = []
    for item in paper.REQUIREMENTS:
        grid = res.grid_noblock.get(item["case"], {})
        xs = sorted(grid)
        if len(xs) < 2:
            continue
        p = [grid[x].cone["limited"]["hot"] for x in xs]
        r = stats.requirement(xs, [q.p for q in p], [q.lo for q in p], [q.hi for q in p], item["threshold"])
        req_lines.append(
            f"The requirement {item['key']} (paper: P >= {item['threshold']} needs at most "
            f"{item['value_deg_s']} deg/s) without Earth blockage: limited, hot {format_requirement(r)} "
            "deg/s (3 sigma)."
        )
    head = [
        "### Which readings bring SepNav to the paper",
        "",
        "The paper's visibility rule is the antenna cone alone; it never mentions the Earth. Read literally, a "
        "satellite inside the cone counts as seen even when the Earth is in between (`[gnss] earth_blockage = "
        f"false`; the grid below: {nob_n} trials per point, the dashed curves of Figures 11-16). SepNav's answer "
        "stays the physical model (the Earth blocks); the readings explain the paper. P (hot, cone) with its "
        "Wilson interval; 'inside': the paper's value in the interval ('>=': reached).",
        "",
        table(
            [
                "published number",
                "paper",
                "physical model (base)",
                "no Earth blockage",
                "no Earth blockage together with (3 deg/s, sensitivity trials)",
            ],
            rows,
        ),
        "",
        *lines,
        "",
    ]
    return (
        head
        + (
            [f"No reading brings these inside: {'; '.join(stubborn)}.", ""]
            if stubborn
            else ["Every published probability is inside the interval of at least one reading.", ""]
        )
        + why_readings(res, readings)
        + ([" ".join(req_lines), ""] if req_lines else [])
    )


# Depression of the Earth's limb below the local horizontal seen from the paper's 200 km orbit (spherical Earth of
# 6371 km): the Earth fills the directions more than this far below the horizontal.
LIMB_DEPRESSION_DEG = math.degrees(math.acos(6371.0 / (6371.0 + 200.0)))


def sil_reach(res):
    n, reach = 0, 0
    for item in paper.PROBABILITIES:
        r = res.sil.get(item["case"], {}).get(item["sep3"]) if res.sil else None
        if r is None:
            continue
        n += 1
        reach += r.sil[item["problem"]]["hot"].hi >= item["value"]
    if n == 0:
        return "the time-domain estimator did not run at the paper's points in this plan"
    return (
        f"the time-domain estimator (SIL, hot) reaches {reach} of the {n} published values at the points where it ran"
    )


def why_readings(res, readings):
    """Why the Earth reading moves the spin case and hardly the aero case, from the runs' own numbers."""

    def shift(case, pr):
        # Paired: the sensitivity rows share their trials' draws; else the grid points (the no-Earth grid's trials
        # are the first of the base grid's).
        rows = res.sens.get("earth", [])
        b = next((r.result for r in rows if r.case == case and r.base), None) or res.grid[case].get(3.0)
        n = next((r.result for r in rows if r.case == case and not r.base), None) or res.grid_noblock.get(case, {}).get(
            3.0
        )
        return None if b is None or n is None else n.cone[pr]["hot"].p - b.cone[pr]["hot"].p

    out = []
    spin = [shift("spin", pr) for pr in PROBLEMS]
    aero = [shift(c, pr) for c in ("aero_dx010", "aero_dx015") for pr in PROBLEMS]
    if all(x is not None for x in spin + aero):
        alpha = []
        for case in ("aero_dx010", "aero_dx015"):
            disp = res.dispersion.get(case, {}).get(3.0)
            if disp:
                v = samples(disp, "alpha_max_deg")
                alpha.append(sum(v) / len(v))
        half = (
            f" (mean alpha_max {', '.join(f'{a:.0f}' for a in alpha)} deg: "
            f"half-angles near {90 - max(alpha):.0f}-{90 - min(alpha):.0f} deg)"
            if alpha
            else ""
        )
        out.append(
            f"Why the Earth reading moves the spin case (P hot {min(spin):+.2f} to {max(spin):+.2f}) more than the "
            f"aero case ({min(aero):+.2f} to {max(aero):+.2f}; paired shifts of the Earth rows): the spin cone is "
            "about the momentum K, fixed in inertial space while the satellite goes round its orbit, so for part of "
            "each orbit the cone looks at the Earth, which covers the directions more than "
            f"{LIMB_DEPRESSION_DEG:.0f} deg below the horizontal; the aero cone is about the velocity, which stays "
            "horizontal, and its half-angle is 90 deg - alpha_max" + half + ", so it reaches the Earth only at its "
            "lower edge. What still separates the aero numbers from the paper is the cone itself (alpha_max of eq. 10 "
            "and where the cone points), not the Earth: placing it about K with alpha_k overshoots dx = 0.10 "
            "(it ignores the aerodynamic stabilisation), and a denser atmosphere than Table 1's raises P in every "
            "aero case (the atmosphere rows above). The cone's rule itself is stricter than a receiver's, which "
            "tracks satellites that leave the always-visible cone for part of each turn: " + sil_reach(res) + "."
        )
    return out + ([""] if out else [])


def gap_summary(res):
    """The main question: why the cone values are below the paper's, from the sensitivity numbers."""
    out = ["## The gap to the paper at the largest separation errors", ""]
    if not res.sens:
        return out + ["Sensitivity runs were not part of this plan; see the full `make reproduce` report.", ""]
    out += [
        "Shift of P (hot, cone estimator, 3 sigma 3 deg/s) by each candidate reason, against the gap it would "
        "have to close (first row; a published '>=' value taken as its bound). Sensitivity runs have their own trial "
        "count (below); a shift smaller than about 2 x their interval half-width is not resolved.",
        "",
        candidate_table(res),
        "",
    ] + readings_section(res)
    rows = []
    for case in CASES:
        for pr in PROBLEMS:
            g = res.grid[case][max(res.grid[case])]
            hot = g.cone[pr]["hot"]
            target = next(
                (
                    i
                    for i in paper.PROBABILITIES
                    if i["case"] == case and i["problem"] == pr and i["sep3"] == max(res.grid[case])
                ),
                None,
            )
            ups = [e for e in sens_effects(res, case, pr) if e.delta > 0]
            for e in sorted(ups, key=lambda e: -e.delta)[:3]:
                rows.append(
                    [
                        CASES[case]["label"],
                        pr,
                        f"{hot.p:.3f}",
                        target["value"] if target else "-",
                        f"{e.table}: {e.label}",
                        pci(e.prob),
                        f"{e.delta:+.3f}",
                    ]
                )
    notes = [
        "How far each candidate can count as the paper's reason (the shifts are the table's; this is what the "
        "paper fixes and what it leaves open):",
        "",
        "- *Constellation*: the paper does not list its constellation; the real 2012 almanac (31 GPS) is data, "
        "so its shift is a genuine correction of SepNav's nominal 24 + 24.",
        "- *Antenna*: the paper's own rule delta_c = 180 deg - 2 alpha is a 90 deg (hemisphere) field; a "
        "wider field is outside the paper's stated model, so its shift says how sensitive the answer is, "
        "not what the paper did.",
        "- *Atmosphere*: the paper's density is pinned by its Table 1 (SepNav's `implied` profile reproduces "
        "it, section Table 1); a denser model explains the aero gap only if the paper's eq. 8 used another "
        "density than its Table 1.",
        "- *Cone axis*: the paper does not say how it placed the cone in its geometry; about K with alpha_k "
        "(the spin model) instead of about the velocity with alpha_max changes the aero answer strongly.",
        "- *Earth blockage*: the paper's visibility rule is the antenna cone alone and never mentions the "
        "Earth; counting every satellite inside the cone, even behind the Earth, is a literal reading of it, "
        "not physics (the Earth fills about 40 % of the sky seen from 200 km). Its shift, alone and with the "
        "other readings, is the next section's.",
        "- *alpha_max convention*: the study evaluates eq. 10 in the paper's convention (6371 km + 200 km, "
        "circular speed, density at 200 km; `sepnav dispersion` and the campaign alike); the physical one "
        "(the trial's air-relative state, the density at its ellipsoidal height) has less air, so larger "
        "alpha_max and a narrower cone: its row is a shift away from the paper.",
        "- *Margin, window*: small against the gaps.",
        "- *Estimator*: " + between_text(res),
        "",
    ]
    out += notes
    return out + [
        "The three variants that raise the probability most, per case and problem (hot mode, cone "
        "estimator, largest separation error; every variant, including those that lower it, is in the "
        "sensitivity tables below):",
        "",
        table(["case", "problem", "SepNav base", "paper", "variant", "P with variant", "delta"], rows),
        "",
    ]

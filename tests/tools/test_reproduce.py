"""The reproduction tool (tools/sepnav_tools/reproduce): its pure computations, its errors, and one tiny end to
end run (cone only, a few trials) into a temporary folder."""

import json
import math
import pathlib

import numpy as np
import pytest

from sepnav_tools.reproduce import __main__ as cli
from sepnav_tools.reproduce import laws, paper, report, stats, study
from sepnav_tools.reproduce.runner import ReproduceError, column, read_csv, read_summary


# ------------------------------------------------------------------------------------------ pure computations
def test_step_cdf_is_right_continuous_steps_of_one_over_n():
    x, f = stats.step_cdf([3.0, 1.0, 2.0, float("nan")])
    assert list(x) == [1.0, 2.0, 3.0]
    assert list(f) == pytest.approx([1 / 3, 2 / 3, 1.0])
    with pytest.raises(ValueError):
        stats.step_cdf([float("nan")])


def test_wilson_ends_and_known_value():
    assert stats.wilson(0, 10)[0] == 0.0
    assert stats.wilson(10, 10)[1] == 1.0
    lo, hi = stats.wilson(81, 100)
    assert lo == pytest.approx(0.7222, abs=1e-4) and hi == pytest.approx(0.8749, abs=1e-4)


def test_crossing_brackets_interpolates_and_flags_the_grid_ends():
    xs = [0, 1, 2, 3]
    v, st = stats.crossing(xs, [0.99, 0.95, 0.85, 0.7], 0.9)
    assert st == "bracketed" and v == pytest.approx(1.5)
    assert stats.crossing(xs, [0.8, 0.7, 0.6, 0.5], 0.9) == (None, "below_grid")
    assert stats.crossing(xs, [0.99, 0.98, 0.97, 0.96], 0.9) == (3.0, "above_grid")
    # unsorted input is sorted first
    assert stats.crossing([3, 0, 2, 1], [0.7, 0.99, 0.85, 0.95], 0.9)[0] == pytest.approx(1.5)


def test_requirement_is_resolved_only_when_the_interval_edges_cross_within_a_step():
    xs = [0, 1, 2, 3]
    p = [0.99, 0.95, 0.85, 0.7]
    r = stats.requirement(xs, p, [x - 0.01 for x in p], [x + 0.01 for x in p], 0.9)
    assert r["resolved"] and r["status"] == "bracketed"
    lo, hi = r["range"]
    assert lo < 1.5 < hi
    wide = stats.requirement(xs, p, [x - 0.2 for x in p], [min(1, x + 0.2) for x in p], 0.9)
    assert not wide["resolved"]


def test_analytic_laws_normalise_and_match_the_model_moments_of_table2():
    # eq. 7 in the normalisable form: F(c) = 0, F -> 1
    c, s = laws.spin_params(3.0)
    assert stats.psi_dot_cdf(c, c, s) == pytest.approx(0.0)
    assert stats.psi_dot_cdf(c + 20 * s, c, s) == pytest.approx(1.0)
    m = laws.spin_moments(3.0)
    # the model's quadratures (sepnav dispersion --json analytic_mean / analytic_std, tests/sim/app): 53.48 deg
    assert m["alpha_k_deg"][0] == pytest.approx(53.48, abs=0.05)
    assert m["psi_dot_deg_s"][0] == pytest.approx(paper.TABLE2["formula"]["psi_dot_deg_s"][0], abs=0.01)
    # eq. 4: Rayleigh mean s sqrt(pi/2) at t_d = 20 s
    sr = laws.rayleigh_s_deg(20.0)
    mean, _ = stats.law_moments(lambda a: stats.rayleigh_cdf(a, sr), 0.0, 12 * sr)
    assert mean == pytest.approx(sr * math.sqrt(math.pi / 2), rel=1e-3)


# ------------------------------------------------------------------------------------------ synthetic folder
def synthetic_summary(p_hot=0.8, n=100):
    block = {pr: {m: p_hot - 0.05 * i for i, m in enumerate(study.MODES)} for pr in study.PROBLEMS}
    ci = {pr: {m: list(stats.wilson(round(v * n), n)) for m, v in block[pr].items()} for pr in block}
    return {
        "trials": n,
        "probabilities": block,
        "ci95": ci,
        "primary_estimator": "cone",
        "estimators": {"cone": {"probabilities": block, "ci95": ci, "total_probability": block}},
        "code_version": "test",
    }


def write_campaign(folder, summary):
    folder.mkdir(parents=True)
    (folder / "summary.json").write_text(json.dumps(summary))
    return folder


def test_tables_from_a_synthetic_campaign_folder(tmp_path):
    grid = {}
    for case in study.CASES:
        grid[case] = {}
        for i, sep3 in enumerate((0.0, 1.0, 2.0, 3.0)):
            d = write_campaign(tmp_path / f"{case}-{sep3}", synthetic_summary(0.99 - 0.05 * i))
            grid[case][sep3] = study.campaign_result(d, False)
    res = study.StudyResult(plan=study.PLANS["tiny"], grid=grid)
    rows = report.requirement_rows(res)
    assert len(rows) == 3 * 2 * 3
    # hot: 0.99, 0.94, 0.89, 0.84 -> P >= 0.9 crossing at 1 + 0.04/0.05 = 1.8
    assert rows[0][3].startswith("1.80")
    text = "\n".join(report.paper_comparison(res))
    assert "0.91" in text and "0.840 [" in text  # paper column and SepNav's value at 3 deg/s
    assert "not on this plan's grid" not in text  # 1 deg/s is on this grid


def test_results_are_named_records(tmp_path):
    d = write_campaign(tmp_path / "one", synthetic_summary(0.8))
    r = study.campaign_result(d, False)
    assert isinstance(r, study.CampaignResult) and r.sil is None and r.trials == 100
    hot = r.cone["limited"]["hot"]
    assert isinstance(hot, study.Prob) and hot.p == pytest.approx(0.8) and hot.lo < hot.p < hot.hi
    assert report.pci(hot) == f"0.800 [{hot.lo:.3f}, {hot.hi:.3f}]"


def test_earth_blockage_and_alpha_max_convention_variants_are_studied(tmp_path):
    for case in study.CASES:
        v = study.sensitivity_variants(case, tmp_path)
        earth = dict(v["earth"])
        assert earth["no Earth blockage (the paper's antenna cone alone)"] == {"gnss": {"earth_blockage": False}}
        assert all(ov is None or ov["gnss"]["earth_blockage"] is False for _, ov in v["readings"])
        assert ("convention" in v) == (case != "spin")
    conv = dict(study.sensitivity_variants("aero_dx010", tmp_path)["convention"])
    ov = next(o for o in conv.values() if o)
    text = study.scenario_text({"satellite": {"static_stability": 0.1}}, ov, "t")
    assert 'alpha_max_convention = "physical"' in text
    assert "earth_blockage = false" in study.scenario_text({}, study.NO_BLOCKAGE, "t")
    for name in ("earth", "convention", "readings"):
        assert name in study.PLANS["full"].sensitivity and name in study.PLANS["quick"].sensitivity
    assert study.PLANS["full"].noblock_trials > 0 and study.PLANS["quick"].noblock_trials > 0


def test_readings_section_says_which_reading_brings_each_number_inside(tmp_path):
    grid, noblock = {}, {}
    for case in study.CASES:
        grid[case], noblock[case] = {}, {}
        for sep3 in (0.0, 1.0, 3.0):
            grid[case][sep3] = study.campaign_result(
                write_campaign(tmp_path / f"{case}-{sep3}", synthetic_summary(0.5)), False
            )
            # 0.905 of 10^4 trials: the interval [0.899, 0.911] holds 0.91 and nothing else published
            noblock[case][sep3] = study.campaign_result(
                write_campaign(tmp_path / f"{case}-{sep3}-nob", synthetic_summary(0.905, n=10000)), False
            )
    res = study.StudyResult(plan=study.PLANS["tiny"], grid=grid, grid_noblock=noblock)
    text = "\n".join(report.readings_section(res))
    assert "no Earth blockage*: 3 of 7 inside (spin_limited, dx015_limited, dx015_full)" in text
    assert "physical model (base)*: 0 of 7 inside" in text
    assert "No reading brings these inside: spin_full" in text  # 0.905 overshoots 0.77: 'above'
    assert "'no Earth blockage', above" in text


def test_malformed_summary_names_the_file_and_field(tmp_path):
    s = synthetic_summary()
    del s["estimators"]["cone"]["ci95"]["full"]["cold"]
    d = write_campaign(tmp_path / "bad", s)
    with pytest.raises(ReproduceError, match=r"summary.json: field 'estimators.cone.ci95.full.cold' missing"):
        study.campaign_result(d, False)
    (tmp_path / "bad" / "summary.json").write_text("{not json")
    with pytest.raises(ReproduceError, match="summary.json: not valid JSON"):
        read_summary(tmp_path / "bad")
    with pytest.raises(ReproduceError, match=r"nowhere/summary.json: cannot read"):
        read_summary(tmp_path / "nowhere")
    s = synthetic_summary()
    s["estimators"]["cone"]["probabilities"]["limited"]["hot"] = "high"
    d = write_campaign(tmp_path / "bad2", s)
    with pytest.raises(ReproduceError, match=r"field 'estimators.cone.probabilities.limited.hot' is not a number"):
        study.campaign_result(d, False)


def test_missing_binary_is_one_clear_line_not_a_traceback(tmp_path, capsys):
    rc = cli.main(["--plan", "tiny", "--build", str(tmp_path / "nobuild"), "--out", str(tmp_path / "r")])
    err = capsys.readouterr().err
    assert rc == 2
    assert "sepnav binary not found" in err and str(tmp_path / "nobuild" / "bin" / "sepnav") in err
    assert "Traceback" not in err


def test_the_cache_is_keyed_by_the_sepnav_binary(tmp_path, monkeypatch):
    # Two builds whose binaries differ by one byte: the same campaign gets two cache folders, and a build reuses
    # only its own finished runs.
    from sepnav_tools.reproduce import runner

    calls = []

    def fake_sepnav(cmd, what):
        calls.append(cmd)
        pathlib.Path(cmd[cmd.index("--out") + 1]).mkdir(parents=True)
        return ""

    monkeypatch.setattr(runner, "run_cmd", fake_sepnav)
    builds = []
    for k, tail in enumerate([b"", b"\0"]):
        b = tmp_path / f"build{k}"
        (b / "bin").mkdir(parents=True)
        exe = b / "bin" / "sepnav"
        exe.write_bytes(b"#!/bin/sh\necho '  --cone-memo TEXT'\n" + tail)  # its help lists the memo option
        exe.chmod(0o755)
        builds.append(b)
    cache = tmp_path / "cache"
    r0, r1 = runner.Runner(builds[0], cache), runner.Runner(builds[1], cache)
    assert r0.binary != r1.binary
    out0 = r0.campaign("c", "[sil]\n", 3)
    out1 = r1.campaign("c", "[sil]\n", 3)
    assert out0 != out1 and len(calls) == 2
    # the cone memo too: one folder per binary, inside the cache
    memos = [pathlib.Path(c[c.index("--cone-memo") + 1]) for c in calls]
    assert memos[0] != memos[1] and all(m.parent == cache / "cone-memo" for m in memos)
    assert [m.name for m in memos] == [r0.binary, r1.binary]
    (out0 / "summary.json").write_text("{}")
    again = runner.Runner(builds[0], cache)
    assert again.campaign("c", "[sil]\n", 3) == out0
    assert len(calls) == 2 and again.timings[-1].cached


# ------------------------------------------------------------------------------------------ end to end
@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory, build_dir):
    exe = pathlib.Path(build_dir) / "bin" / "sepnav"
    if not exe.exists():
        pytest.skip(f"{exe} not built")
    tmp = tmp_path_factory.mktemp("reproduce")
    rc = cli.main(
        ["--plan", "tiny", "--build", str(build_dir), "--cache", str(tmp / "cache"), "--out", str(tmp / "report")]
    )
    assert rc == 0
    return tmp


def test_tiny_end_to_end_writes_report_and_figures(tiny_run):
    text = (tiny_run / "report" / "reproduction.md").read_text()
    for needle in (
        "SepNav beside every published number",
        "Table 1",
        "Table 2",
        "Requirement",
        "## Run",
        "Total wall time",
    ):
        assert needle in text
    pngs = sorted((tiny_run / "report" / "figures").glob("*.png"))
    assert len(pngs) >= 14
    # the multi-GNSS section (issue 16): every constellation set's column, from its own campaigns
    gnss = text[text.index("## Beyond the paper: GPS, GPS + GLONASS") :]
    for label in ("GPS + GLONASS (the paper)", "GPS + Galileo", "GPS + GLONASS + Galileo + BeiDou"):
        assert label in gnss
    assert "Requirement per constellation set" in gnss
    assert "| - |" not in gnss.split("Requirement per constellation set")[0].split("time-domain")[0]
    for p in pngs:
        assert p.name in text  # every figure is linked from the report


def test_rerun_is_served_from_the_cache(tiny_run, build_dir):
    rc = cli.main(
        [
            "--plan",
            "tiny",
            "--build",
            str(build_dir),
            "--cache",
            str(tiny_run / "cache"),
            "--out",
            str(tiny_run / "report2"),
        ]
    )
    assert rc == 0
    text = (tiny_run / "report2" / "reproduction.md").read_text()
    assert " 0 computed by this invocation" in text and "From an empty cache" in text


def test_the_cone_memo_serves_the_aero_grid_points(tiny_run):
    # The velocity axis follows the orbit alone: every separation error of an aero case (and the other aero case)
    # has the same critical angles trial by trial, computed once into the memo (sim/campaign/cone_memo.hpp).
    memo = tiny_run / "cache" / "cone-memo"
    assert len(list(memo.glob("*/*/*.conememo"))) >= 2
    crit = [f"cone_critical_{p}_{m}_deg" for p in ("limited", "full") for m in ("hot", "warm", "cold")]
    seen = []
    for d in sorted((tiny_run / "cache" / "runs").glob("aero_dx01*_sep[03]-cone-*")):
        seen.append([[r[k] for k in crit] for r in read_csv(d / "trials.csv")])
    assert len(seen) == 4 and all(x == seen[0] for x in seen)


def test_wilson_here_agrees_with_summary_json(tiny_run):
    for d in sorted((tiny_run / "cache" / "runs").glob("spin_sep3-cone-*")):
        s = read_summary(d)
        rows = read_csv(d / "trials.csv")
        for pr in study.PROBLEMS:
            for m in study.MODES:
                k = int(sum(column(rows, f"cone_{pr}_{m}", d / "trials.csv")))
                lo, hi = stats.wilson(k, len(rows))
                assert [lo, hi] == pytest.approx(s["estimators"]["cone"]["ci95"][pr][m], abs=1e-9)
                assert k / len(rows) == pytest.approx(s["estimators"]["cone"]["probabilities"][pr][m])


def test_dispersion_samples_csv_matches_its_json_statistics(tiny_run):
    d = next((tiny_run / "cache" / "runs").glob("dispersion-spin_sep3-*"))
    js = json.loads((d / "summary.json").read_text())
    rows = read_csv(d / "samples.csv")
    assert len(rows) == js["samples"]
    for key in ("alpha_k_deg", "psi_dot_deg_s", "phi_dot_deg_s"):
        v = np.array(column(rows, key, d / "samples.csv"))
        assert v.mean() == pytest.approx(js[key]["mean"], rel=1e-12)
        assert v.std(ddof=1) == pytest.approx(js[key]["std"], rel=1e-9)


def test_the_paper_numbers_live_only_in_paper_py():
    """No published value is typed into the code that computes the report (only the 'paper' data structure)."""
    import re

    pkg = pathlib.Path(cli.__file__).parent
    published = {
        "0.91",
        "0.77",
        "0.74",
        "0.82",
        "20.9",
        "10.8",
        "10.9",
        "53.6",
        "15.5",
        "53.5",
        "15.3",
        "1.98",
        "1.97",
        "0.71",
        "0.18",
        "43480",
        "43190",
        "5990",
        "5640",
    }
    for f in sorted(pkg.glob("*.py")):
        if f.name == "paper.py":
            continue
        code = "\n".join(line.split("#")[0] for line in f.read_text().splitlines())
        found = set(re.findall(r"(?<![\w.])\d+(?:\.\d+)?(?![\w.])", code)) & published
        assert not found, f"{f.name} types the paper's values {sorted(found)}"


def test_a_corrupt_cached_summary_stops_the_tool_with_file_and_field(tiny_run, build_dir, tmp_path, capsys):
    import shutil

    cache = tmp_path / "cache"
    shutil.copytree(tiny_run / "cache", cache)
    victim = next((cache / "runs").glob("aero_dx010_sep3-cone-*")) / "summary.json"
    s = json.loads(victim.read_text())
    del s["estimators"]["cone"]["total_probability"]
    victim.write_text(json.dumps(s))
    rc = cli.main(["--plan", "tiny", "--build", str(build_dir), "--cache", str(cache), "--out", str(tmp_path / "r")])
    err = capsys.readouterr().err
    assert rc == 2
    assert str(victim) in err and "estimators.cone.total_probability.limited.hot" in err
    assert "Traceback" not in err


# ------------------------------------------------------------------------------------------ time to first fix
def synthetic_first_fix(folder, full_s, any_s):
    """A SIL campaign folder's first-fix block and first_fix_cdf.csv for first-fix times (None: never); outages 0."""
    def dist(values, never):
        return {"trials": len(values) + never, "fixed": len(values), "never_fixed": never,
                **{p: {"value_s": None, "ci95": [None, None], "coverage": 0.95, "ranks": [1, 0, 1]}
                   for p in study.PERCENTILES}}

    lines = ["quantity,value_s,count,trials,fraction"]
    block = {"threshold_m": 100.0, "trials": len(full_s), "cdf": "first_fix_cdf.csv"}
    for kind, times in (("any", any_s), ("full", full_s)):
        fixed = sorted(t for t in times if t is not None)
        block[f"first_fix_{kind}"] = dist(fixed, len(times) - len(fixed))
        block[f"longest_outage_{kind}"] = dict(dist([0.0] * len(fixed), 0), never_fixed=0)
        for q, vals, n in ((f"first_fix_{kind}", fixed, len(times)), (f"longest_outage_{kind}", [0.0] * len(fixed),
                                                                       len(fixed))):
            for i, v in enumerate(vals):
                if i + 1 < len(vals) and vals[i + 1] == v:
                    continue
                lines.append(f"{q},{v:.17g},{i + 1},{n},{(i + 1) / n:.17g}")
    (folder / "first_fix_cdf.csv").write_text("\n".join(lines) + "\n")
    return block


def sil_folder(tmp_path, name, full_s, any_s):
    s = synthetic_summary(0.9, n=len(full_s))
    s["estimators"]["sil"] = {"probabilities": s["probabilities"], "ci95": s["ci95"]}
    d = write_campaign(tmp_path / name, s)
    s["estimators"]["sil"]["first_fix"] = synthetic_first_fix(d, full_s, any_s)
    (d / "summary.json").write_text(json.dumps(s))
    return d


def test_first_fix_result_reads_the_block_and_the_cdf(tmp_path):
    full = [120.0, 120.0, 600.0, 2000.0, None]
    d = sil_folder(tmp_path, "sil", full, [60.0, 60.0, 100.0, 2000.0, 30.0])
    ff = study.campaign_result(d, True).first_fix
    assert ff.trials == 5 and ff.never_fixed == {"any": 0, "full": 1} and ff.threshold_m == 100.0
    assert ff.cdf["first_fix_full"] == [(120.0, 2), (600.0, 3), (2000.0, 4)]
    # P(first full fix within T): counts at or below T; the never-fixed trial counts in n, never in k
    assert [ff.count_within("first_fix_full", m * 60.0) for m in study.TTFF_MINUTES] == [2, 3, 3, 4]
    assert ff.count_within("first_fix_full", 119.9) == 0 and ff.count_within("first_fix_full", 120.0) == 2


def test_first_fix_section_tables_from_synthetic_campaigns(tmp_path):
    sil = {}
    for case in study.CASES:
        sil[case] = {}
        for i, sep3 in enumerate((0.0, 3.0)):
            full = [100.0 + 600.0 * i * k for k in range(4)] + [None] * i
            sil[case][sep3] = study.campaign_result(sil_folder(tmp_path, f"{case}-{sep3}", full, full), True)
    res = study.StudyResult(plan=study.PLANS["tiny"], sil=sil)
    figs = {f"ttff_{c}": f"ttff_cdf_{c}.png" for c in study.CASES} | {"ttff_within": "ttff_within_T.png"}
    text = "\n".join(report.first_fix_section(res, figs))
    assert "## Beyond the paper: time to first fix (SIL)" in text
    assert "T = 5 min | T = 15 min | T = 30 min | T = 45 min" in text
    # 3 deg/s: first full fixes at 100, 700, 1300, 1900 s and one never, 5 trials: within 5 min 1, 15 min 2,
    # 30 min 3, 45 min 4
    lo, hi = stats.wilson(1, 5)
    row = next(r for r in text.splitlines() if r.startswith("| spin") and "| 3 | 5 |" in r)
    assert f"0.200 [{lo:.3f}, {hi:.3f}]" in row and "0.800 [" in row
    pct = [r for r in text.splitlines() if r.startswith("| spin") and "| 3 |" in r and "of 5" in r]
    assert len(pct) == 1 and "| 1 of 5 |" in pct[0]
    assert "ttff_within_T.png" in text and "ttff_cdf_spin.png" in text
    empty = study.StudyResult(plan=study.PLANS["tiny"])
    assert "Not run in this mode" in "\n".join(report.first_fix_section(empty, {}))


def test_a_bad_first_fix_cdf_names_the_file_and_line(tmp_path):
    d = sil_folder(tmp_path, "bad", [120.0, 600.0], [60.0, 600.0])
    path = d / "first_fix_cdf.csv"
    lines = path.read_text().splitlines()
    bad = [ln.replace("first_fix_full,600,2,2", "first_fix_full,100,2,2") for ln in lines]
    path.write_text("\n".join(bad) + "\n")
    line = next(i for i, ln in enumerate(bad) if ln.startswith("first_fix_full,100")) + 1
    with pytest.raises(ReproduceError, match=rf"first_fix_cdf.csv:{line}: first_fix_full value 100 count 2 of 2"):
        study.campaign_result(d, True)
    path.write_text("\n".join(lines[:1] + ["first_fix_soon,1,1,2,0.5"] + lines[1:]) + "\n")
    with pytest.raises(ReproduceError, match=r"first_fix_cdf.csv:2: column 'quantity' is 'first_fix_soon'"):
        study.campaign_result(d, True)
    s = json.loads((d / "summary.json").read_text())
    del s["estimators"]["sil"]["first_fix"]
    (d / "summary.json").write_text(json.dumps(s))
    with pytest.raises(ReproduceError, match=r"summary.json: field 'estimators.sil.first_fix' missing"):
        study.campaign_result(d, True)


def test_tiny_first_fix_section_matches_trials_csv(tiny_run):
    text = (tiny_run / "report" / "reproduction.md").read_text()
    assert "## Beyond the paper: time to first fix (SIL)" in text
    for d in sorted((tiny_run / "cache" / "runs").glob("*_sep*-both-*")):
        ff = study.campaign_result(d, True).first_fix
        rows = [r for r in read_csv(d / "trials.csv") if r["sil_valid"] == "1"]
        assert ff.trials == len(rows) > 0
        full = [float(r["sil_first_fix_full_s"]) for r in rows]
        for m in study.TTFF_MINUTES:
            assert ff.count_within("first_fix_full", m * 60.0) == sum(0 <= t <= m * 60.0 for t in full)
        assert ff.never_fixed["full"] == sum(t < 0 for t in full)

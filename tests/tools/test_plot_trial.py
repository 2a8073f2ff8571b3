"""The trial page (tools/plot_trial, sepnav plot-trial): its panels' data against an independent decode of the log,
the PNG and HTML pages, a replay log without the truth, a campaign trial run again, and the errors.

The logs are made here with the built sepnav: a short SIL trial (in-process, logged), its measurements as RINEX
replayed through fsw_node over udpm inside tools/netns_run with lcm-logger recording, and a two-trial SIL campaign.
"""
import base64
import csv
import json
import math
import pathlib
import re
import struct
import subprocess

import lcm
import numpy as np
import pytest

from sepnav_tools import plot_trial
from sepnav_tools.channels import channel
from sepnav_tools.plot_trial_data import trial_panels

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOOL = ROOT / "tools" / "plot_trial"
URL = "udpm://239.255.76.67:7667?ttl=0"
# A spin-stabilized trial whose first full fix comes within the short window (seed and window chosen so).
SEED, DURATION = 4, 240


def run(argv, **kw):
    return subprocess.run([str(a) for a in argv], capture_output=True, text=True, timeout=600, **kw)


@pytest.fixture(scope="module")
def sil_log(build_dir, tmp_path_factory):
    log = tmp_path_factory.mktemp("sil") / "sil.lcmlog"
    r = run([build_dir / "bin" / "sepnav", "sil", "--trials", "1", "--seed", SEED, "--duration", DURATION,
             "--log", log, "--json"])
    assert r.returncode == 0, r.stderr
    return log


def decode(path):
    """Every message of the log by channel, decoded here with the generated types (not through sepnav_tools)."""
    import sepnav

    types = {channel("ATTITUDE"): sepnav.attitude_t, channel("NAV_SOLUTION"): sepnav.nav_solution_t,
             channel("CHANNELS"): sepnav.channel_status_t, channel("SKY"): sepnav.sky_t,
             channel("TRIAL"): sepnav.trial_t, channel("TRIAL_RESULT"): sepnav.trial_result_t}
    out = {k: [] for k in types}
    log = lcm.EventLog(str(path), "r")
    for ev in log:
        if ev.channel in types:
            out[ev.channel].append(types[ev.channel].decode(ev.data))
    log.close()
    return out


# ------------------------------------------------------------------------------------------ panels against the log
def test_fix_panel_and_time_to_first_fix_against_the_log(sil_log):
    msgs = decode(sil_log)
    p = trial_panels(str(sil_log))
    truth = {a.utime: np.array(a.r_ecef_m) for a in msgs[channel("ATTITUDE")]}
    nav = msgs[channel("NAV_SOLUTION")]
    assert [n.epoch for n in nav] == list(range(DURATION + 1))       # one per epoch, in order
    assert list(p.fix.epoch) == list(range(DURATION + 1))
    assert list(p.fix.problem) == [n.problem for n in nav]
    assert list(p.fix.num_used) == [n.num_used for n in nav]
    assert p.fix.full_feasible.tolist() == [list(n.full_feasible) for n in nav]
    assert p.fix.limited_feasible.tolist() == [list(n.limited_feasible) for n in nav]
    err = [math.dist(n.pos_ecef_m, truth[n.utime]) if n.status == 0 and n.problem > 0 else math.nan for n in nav]
    np.testing.assert_allclose(p.fix.error_3d_m, np.array(err), rtol=1e-12, atol=0)  # NaN where no fix
    gdop = [n.gdop if n.status == 0 and n.problem > 0 else math.nan for n in nav]
    np.testing.assert_array_equal(p.fix.gdop, np.array(gdop))
    # The first epoch with an error of at most 100 m (the trial's full threshold), any problem and full only.
    good = [i for i, e in enumerate(err) if e <= 100.0]
    good_full = [i for i in good if nav[i].problem == 2]
    assert good_full, "the test trial must reach a full fix within the window (pick another SEED)"
    assert p.fix.first_fix_any.threshold_m == 100.0
    assert p.fix.first_fix_any.time_s == nav[good[0]].utime * 1e-6
    assert p.fix.first_fix_full.time_s == nav[good_full[0]].utime * 1e-6
    assert p.fix.first_fix_any.epochs_within == len(good)
    # Consistent with the assessor: a full fix within the threshold while feasible is a success.
    res = msgs[channel("TRIAL_RESULT")][-1]
    assert p.info["result"]["cells"]["full_hot"]["success"] == bool(res.success[3])
    feasible_good = [i for i in good_full if nav[i].full_feasible[0]]
    assert bool(res.success[3]) == bool(feasible_good)
    # The assessor's trial_result_t (sim/sil/first_fix.hpp) and the page (sepnav_tools.first_fix) on the same epochs.
    assert res.first_fix_threshold_m == p.fix.first_fix_any.threshold_m
    for k, f in enumerate((p.fix.first_fix_any, p.fix.first_fix_full)):
        assert res.first_fix_s[k] == f.time_s
        assert res.longest_outage_s[k] == f.longest_outage_s
    assert p.info["result"]["first_fix"]["full_s"] == res.first_fix_s[1]


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_assessor_and_page_agree_on_outages(build_dir, tmp_path, seed):
    """sim/sil/first_fix.hpp (the logged trial_result_t) against sepnav_tools.first_fix (the page) on the same
    epochs, at an 8 m threshold so that the fixes come and go: the first fix and the longest outage, both kinds."""
    scen = tmp_path / "tight.toml"
    scen.write_text("# fixes within 8 m come and go\n[sil]\nfirst_fix_threshold_m = 8.0\n")
    log = tmp_path / "tight.lcmlog"
    r = run([build_dir / "bin" / "sepnav", "sil", "--scenario", scen, "--trials", "1", "--seed", seed,
             "--duration", 600, "--log", log, "--json"])
    assert r.returncode == 0, r.stderr
    res = decode(log)[channel("TRIAL_RESULT")][-1]
    p = trial_panels(str(log))
    assert res.first_fix_threshold_m == 8.0 == p.fix.first_fix_any.threshold_m  # the trial's own threshold
    for k, f in enumerate((p.fix.first_fix_any, p.fix.first_fix_full)):
        assert res.first_fix_s[k] == (-1.0 if f.time_s is None else f.time_s)
        assert res.longest_outage_s[k] == (-1.0 if f.longest_outage_s is None else f.longest_outage_s)


def test_channel_panel_against_the_log(sil_log):
    msgs = decode(sil_log)
    p = trial_panels(str(sil_log)).channels
    status = msgs[channel("CHANNELS")]
    assert list(p.t_s) == [s.utime * 1e-6 for s in status]
    seen = set()
    for j, s in enumerate(status):
        on = {}
        for c in s.channels:
            if c.prn:
                on[(c.system, c.prn)] = c
        for i, sat in enumerate(p.sats):
            if sat in on:
                assert p.state[i, j] == on[sat].state
                assert p.cn0_dbhz[i, j] == pytest.approx(on[sat].cn0_dbhz, abs=0.0)
                seen.add(sat)
            else:
                assert p.state[i, j] == -1 and math.isnan(p.cn0_dbhz[i, j])
    assert seen == set(p.sats) and len(p.sats) >= 4
    assert (p.state == 2).any() and (p.state == -1).any()      # some satellites tracked, some on no channel
    assert any(len(set(row)) > 1 for row in p.state)           # and a satellite whose state changes in the trial


def test_sky_panel_against_the_log(sil_log):
    msgs = decode(sil_log)
    p = trial_panels(str(sil_log))
    sky = p.sky
    tracking = {s.epoch: {(c.system, c.prn) for c in s.channels if c.state == 2} for s in msgs[channel("CHANNELS")]}
    rows = [(m.epoch, s) for m in msgs[channel("SKY")] for s in m.sats if s.flags & 1]
    assert len(msgs[channel("SKY")]) == DURATION + 1
    assert len(rows) == sky.t_s.size > 0
    # Every satellite of both constellations in each epoch, the same ones throughout.
    ids = {tuple((s.system, s.prn) for s in m.sats) for m in msgs[channel("SKY")]}
    assert len(ids) == 1 and {s for s, _ in next(iter(ids))} == {1, 2}
    assert len(set(next(iter(ids)))) == len(next(iter(ids)))
    off = np.array([math.degrees(s.off_boresight_rad) for _, s in rows])
    # The line of sight the simulator rotated into body axes gives back its own off-boresight angle (float32).
    np.testing.assert_allclose(sky.off_boresight_deg, off, atol=2e-3)
    cats = [3 if (s.system, s.prn) in tracking[e] else 2 if s.flags & 8 else 0 if not s.flags & 2 else 1
            for e, s in rows]
    assert list(sky.category) == cats
    assert {0, 1, 3} <= set(cats)     # blocked, outside the field and tracked all occur in this trial
    # Tracked satellites are ones the simulator reported to the receiver (flag 16) at that epoch or just before.
    tracked_rows = [s for (e, s), c in zip(rows, cats, strict=True) if c == 3]
    assert sum(1 for s in tracked_rows if s.flags & 16) >= 0.95 * len(tracked_rows)
    assert sky.antenna_field_deg == pytest.approx(90.0) and not sky.antenna_table


def test_attitude_panel_against_the_log(sil_log):
    msgs = decode(sil_log)
    a = trial_panels(str(sil_log)).attitude
    params = dict(zip(msgs[channel("TRIAL")][0].param_name, msgs[channel("TRIAL")][0].param_value, strict=True))
    jx, jn = params["jx_kgm2"], params["jn_kgm2"]
    angles = []
    for m in msgs[channel("ATTITUDE")]:
        h = np.array([jx, jn, jn]) * np.array(m.omega_body_rad_s)
        angles.append(math.degrees(math.acos(h[0] / np.linalg.norm(h))))
    np.testing.assert_allclose(a.angle_to_momentum_deg, angles, atol=1e-9)
    np.testing.assert_allclose(a.angle_of_attack_deg, [math.degrees(m.angle_of_attack_rad)
                                                       for m in msgs[channel("ATTITUDE")]], atol=0)
    # Eq. 5's alpha_k is the nutation angle of the separated body: the axis-to-momentum angle at t = 0.
    assert a.alpha_k_deg == pytest.approx(math.degrees(params["alpha_k_rad"]))
    assert a.angle_to_momentum_deg[0] == pytest.approx(a.alpha_k_deg, abs=1e-6)


# ------------------------------------------------------------------------------------------ the pages
def png_size(path):
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_png_and_html_pages_from_the_tool(build_dir, sil_log, tmp_path):
    png, page = tmp_path / "page.png", tmp_path / "page.html"
    r = run([TOOL, "--build", build_dir, sil_log, "--out", png, "--html", page, "--json"])
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    p = trial_panels(str(sil_log))
    assert out["first_full_fix_s"] == p.fix.first_fix_full.time_s and out["missing"] == {}
    assert png_size(png) == (17 * 80, 24 * 80)
    text = page.read_text()
    images = re.findall(r"src='data:image/png;base64,([A-Za-z0-9+/=]+)'", text)
    assert len(images) == 4 and all(base64.b64decode(i)[:4] == b"\x89PNG" for i in images)
    assert "http" not in text.replace("http-equiv", "")                  # self-contained
    assert "time to first fix within 100 m" in text
    assert trial_panels(str(sil_log), threshold_m=30.0).fix.first_fix_any.threshold_m == 30.0


def test_sepnav_subcommand_passes_every_argument_to_the_tool(build_dir, sil_log, tmp_path):
    # The drawing is the tool's (above); here the plumbing: arguments, --help and the exit status come through.
    sepnav = build_dir / "bin" / "sepnav"
    r = run([sepnav, "plot-trial", "--help"])
    assert r.returncode == 0 and "--threshold" in r.stdout and "campaign folder" in r.stdout
    r = run([sepnav, "plot-trial", sil_log, "--trial", "7", "--out", tmp_path / "x.png"])
    assert r.returncode == 1 and "no trial 7 in the log (trials: 0)" in r.stderr
    assert not (tmp_path / "x.png").exists()


# ------------------------------------------------------------------------------------------ a log without truth
def test_replay_log_draws_what_it_has_and_names_the_rest(build_dir, sil_log, tmp_path):
    sepnav = build_dir / "bin" / "sepnav"
    obs, nav = tmp_path / "t.rnx", tmp_path / "t_nav.rnx"
    r = run([sepnav, "sil2rinex", "--log", sil_log, "--obs", obs, "--nav", nav])
    assert r.returncode == 0, r.stderr
    replay_log = tmp_path / "replay.lcmlog"
    # The wheel's lcm-logger binary itself (its bin/ script is a Python wrapper that a TERM would orphan it from);
    # TERM, not INT: a non-interactive shell starts its background jobs with SIGINT ignored.
    logger = pathlib.Path(lcm.__file__).resolve().parent.parent / "bin" / "lcm-logger"
    script = (f"{logger} -f --lcm-url '{URL}' {replay_log} >/dev/null 2>&1 & L=$!; "
              f"{build_dir}/bin/fsw_node --lcm '{URL}' >/dev/null & F=$!; sleep 0.5; "
              f"{sepnav} replay --obs {obs} --nav {nav} --lcm '{URL}' --no-ground-options >/dev/null; rc=$?; "
              "sleep 0.5; kill -TERM $L $F; wait $L $F; exit $rc")
    r = run([ROOT / "tools" / "netns_run", "--", "bash", "-c", script])
    assert r.returncode == 0, r.stderr
    p = trial_panels(str(replay_log))
    assert set(p.missing) == {"sky", "fix error", "attitude"}
    assert p.fix is not None and p.fix.error_3d_m is None and p.fix.first_fix_any is None
    assert p.channels is not None and (p.channels.state == 2).any()
    # The replay reproduces the SIL's fixes epoch by epoch (docs/replay.md): the same problems solved.
    sil = trial_panels(str(sil_log)).fix
    assert p.fix.problem.size == sil.problem.size and (p.fix.problem == sil.problem).all()
    png = tmp_path / "replay.png"
    r = run([TOOL, "--build", build_dir, replay_log, "--out", png])
    assert r.returncode == 0, r.stderr
    assert "not drawn: sky" in r.stderr and "not drawn: attitude" in r.stderr
    assert png_size(png)[0] > 0


# ------------------------------------------------------------------------------------------ a campaign trial
def test_campaign_trial_is_run_again_and_matches_its_row(build_dir, tmp_path):
    scen = tmp_path / "short.toml"
    scen.write_text("# a short SIL campaign for the trial page test\n[sil]\nduration_s = 150.0\n"
                    "[campaign]\nestimator = \"sil\"\nhot_s = 20.0\n")
    out = tmp_path / "camp"
    r = run([build_dir / "bin" / "sepnav", "campaign", "--scenario", scen, "--trials", "3", "--seed", "9",
             "--out", out, "--jobs", "1"])
    assert r.returncode == 0, r.stderr
    keep = tmp_path / "trial2.lcmlog"
    png = tmp_path / "camp.png"
    r = run([TOOL, "--build", build_dir, out, "--trial", "2", "--out", png, "--keep-log", keep])
    assert r.returncode == 0, r.stderr
    assert "the rerun's six outcomes, first-feasible times and time to first fix equal trials.csv" in r.stderr
    p = trial_panels(str(keep))
    assert p.trial == 2 and p.info["seed"] == 9
    with (out / "trials.csv").open() as f:
        row = next(r for r in csv.DictReader(f) if r["trial"] == "2")
    for problem in ("limited", "full"):
        for mode in ("hot", "warm", "cold"):
            cell = p.info["result"]["cells"][f"{problem}_{mode}"]
            assert cell["first_feasible_s"] == float(row[f"sil_first_feasible_{problem}_{mode}_s"])
            assert cell["success"] == (row[f"sil_{problem}_{mode}"] == "1")
    # The campaign's hot_s reached the fsw of the rerun: hot feasibility after 20 s of continuity, not 30 s.
    hot = p.info["result"]["cells"]["limited_hot"]["first_feasible_s"]
    assert hot == -1.0 or hot >= 20.0
    assert png_size(png)[0] > 0
    # A mismatching row is reported, not hidden.
    notes = plot_trial.compare_with_row(p, dict(row, sil_full_cold="1" if row["sil_full_cold"] == "0" else "0"))
    assert notes[0].startswith("WARNING: the rerun differs") and "full cold" in notes[0]
    notes = plot_trial.compare_with_row(p, dict(row, sil_first_fix_full_s="12345"))
    assert notes[0].startswith("WARNING: the rerun differs") and "sil_first_fix_full_s: rerun" in notes[0]
    # an empty threshold cell (a campaign trial that lost its trial_result_t) is not compared
    assert "equal trials.csv" in plot_trial.compare_with_row(p, dict(row, sil_first_fix_threshold_m=""))[0]
    # a trial the campaign stopped once decided: its longest outage (up to the stop) is not compared, the rest is
    stopped = dict(row, sil_stopped_at_s="200", sil_longest_outage_any_s="0", sil_longest_outage_full_s="0")
    notes = plot_trial.compare_with_row(p, stopped)
    assert "equal trials.csv" in notes[0] and "stopped this trial at 200 s" in notes[0]
    notes = plot_trial.compare_with_row(p, dict(stopped, sil_first_fix_full_s="12345"))
    assert notes[0].startswith("WARNING: the rerun differs")


# ------------------------------------------------------------------------------------------ errors
def test_errors_name_what_is_wrong(sil_log, tmp_path, capsys):
    out = ["--out", str(tmp_path / "x.png")]

    def main(*args):
        code = plot_trial.main([str(a) for a in args] + out)
        return code, capsys.readouterr().err

    code, err = main(tmp_path / "none.lcmlog")
    assert code == 1 and "no such log file or campaign folder" in err
    empty = tmp_path / "acks.lcmlog"
    w = lcm.EventLog(str(empty), "w", overwrite=True)
    w.write_event(0, "OTHER_CHANNEL", b"\x00" * 16)
    w.close()
    code, err = main(empty)
    assert code == 1 and "no SepNav trial messages" in err
    bad = tmp_path / "bad.lcmlog"
    w = lcm.EventLog(str(bad), "w", overwrite=True)
    w.write_event(0, channel("SKY"), b"\x00\x01garbage")
    w.close()
    code, err = main(bad)
    assert code == 1 and f"event 0 on {channel('SKY')}" in err
    with pytest.raises(SystemExit) as exc:
        main(tmp_path)
    assert exc.value.code == 2 and "campaign folder: give --trial N" in capsys.readouterr().err
    code, err = main(tmp_path, "--trial", "0")
    assert code == 1 and "not a campaign folder" in err
    out.clear()
    with pytest.raises(SystemExit) as exc:
        main(sil_log)
    assert exc.value.code == 2 and "--out PAGE.png and/or --html" in capsys.readouterr().err
    assert not list(tmp_path.glob("x.png"))

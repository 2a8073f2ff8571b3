"""One page per trial: the body-frame sky, the channels, the fix and the attitude, from an LCM log (docs/sil.md,
"Seeing a trial").

    tools/plot_trial [--build DIR] SOURCE [--trial N] [--out PAGE.png] [--html PAGE.html] [--threshold M]
                     [--keep-log FILE] [--fsw-config FILE] [--dpi N]

SOURCE is an LCM log (`sepnav sil --log`, `tools/sil_run --log`, a HIL, PIL or replay run logged with lcm-logger)
or a campaign folder (`sepnav campaign --out DIR`), whose trial N is run again through `sepnav sil` with the
campaign's seed and scenario text (trial i depends only on (seed, i)) and logged; the rerun's trial_result_t is
checked against the campaign's row of trials.csv. The panels' data come from plot_trial_data.trial_panels; a panel
the log has no messages for is replaced by the reason.
"""
from __future__ import annotations

import argparse
import base64
import csv
import html
import io
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import tomllib

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from sepnav_tools.plot_trial_data import (
    CHANNEL_STATES,
    MODES,
    PROBLEMS,
    SKY_CATEGORIES,
    TrialLogError,
    TrialPanels,
    sat_label,
    trial_panels,
)

ROOT = pathlib.Path(__file__).resolve().parents[2]
SKY_COLOURS = {0: "#b0b0b0", 1: "#dcd6f7", 2: "#f28e2b", 3: "#2ca02c"}
STATE_COLOURS = ["#ffffff", "#d9d9d9", "#f2c14e", "#2ca02c", "#d62728"]   # none, IDLE, ACQUIRING, TRACKING, LOST
PROBLEM_COLOURS = {0: "#ffffff", 1: "#9ecae1", 2: "#08519c"}


class PlotTrialError(RuntimeError):
    """A campaign trial that cannot be run again, or a sepnav run that failed."""


# --------------------------------------------------------------------------------------------- panels
def _minutes(t_s: np.ndarray) -> np.ndarray:
    return np.asarray(t_s, dtype=float) / 60.0


def _missing(ax, what: str, why: str) -> None:
    ax.set_axis_off()
    ax.text(0.5, 0.5, f"{what}: not drawn\n{why}", ha="center", va="center", fontsize=10, wrap=True,
            transform=ax.transAxes, bbox={"boxstyle": "round", "fc": "#fff3cd", "ec": "#d39e00"})


def _absent(fig, spec, p: TrialPanels, key: str, what: str) -> bool:
    """True (and the reason drawn in the panel's place) when the log had nothing for panel `key`."""
    if getattr(p, key) is not None:
        return False
    _missing(fig.add_subplot(spec), what, p.missing[key])
    return True


def gain_contours(off_deg: np.ndarray, gain_dbic: np.ndarray, step_db: float = 2.0) -> list[tuple[float, float]]:
    """(level dBic, off-boresight deg) where the piecewise-linear gain pattern crosses each multiple of step_db.

    The pattern depends on the off-boresight angle only, so each contour is a circle about the boresight.
    """
    out = []
    if len(gain_dbic) < 2 or np.ptp(gain_dbic) == 0.0:
        return out
    lo, hi = math.ceil(gain_dbic.min() / step_db), math.floor(gain_dbic.max() / step_db)
    for level in (k * step_db for k in range(lo, hi + 1)):
        for i in range(len(gain_dbic) - 1):
            g0, g1 = gain_dbic[i], gain_dbic[i + 1]
            if g0 == g1 or not (min(g0, g1) <= level <= max(g0, g1)):
                continue
            a = off_deg[i] + (level - g0) / (g1 - g0) * (off_deg[i + 1] - off_deg[i])
            if not out or abs(out[-1][1] - a) > 1e-9 or out[-1][0] != level:
                out.append((level, float(a)))
    return out


def draw_sky(fig, spec, p: TrialPanels) -> None:
    if _absent(fig, spec, p, "sky", "body-frame sky"):
        return
    s = p.sky
    ax = fig.add_subplot(spec, projection="polar")
    for cat, name in SKY_CATEGORIES.items():
        sel = s.category == cat
        n_sats = len({(a, b) for a, b in zip(s.system[sel], s.prn[sel], strict=True)})
        ax.plot(np.radians(s.azimuth_deg[sel]), s.off_boresight_deg[sel], ".", ms=1.5, color=SKY_COLOURS[cat],
                rasterized=True, label=f"{name} ({np.count_nonzero(sel)} sat-epochs, {n_sats} sats)")
    ring = np.linspace(0, 2 * np.pi, 361)
    ax.plot(ring, np.full_like(ring, s.antenna_field_deg), "k--", lw=1.2,
            label=f"antenna field ({s.antenna_field_deg:.0f} deg off boresight)")
    if s.antenna_table:
        for level, angle in gain_contours(s.gain_off_boresight_deg, s.gain_dbic):
            ax.plot(ring, np.full_like(ring, angle), color="#7f7f7f", lw=0.6, ls=":")
            ax.text(np.radians(60), angle, f"{level:+.0f} dBic", fontsize=7, color="#555555")
    ax.set_rlim(0, 180)
    ax.set_rticks([30, 60, 90, 120, 150, 180])
    ax.set_rlabel_position(100)
    ax.set_thetagrids([0, 90, 180, 270], ["+y", "+z", "-y", "-z"])
    ax.set_title("Sky in the antenna frame: off-boresight angle (centre: body +x), azimuth about +x", fontsize=10)
    ax.legend(loc="upper left", bbox_to_anchor=(-0.05, -0.06), fontsize=8, markerscale=8, frameon=False)


def _fmt_s(v: float | None) -> str:
    return "never" if v is None else f"{v:.0f} s ({v / 60.0:.1f} min)"


def info_lines(p: TrialPanels, notes: list[str]) -> list[str]:
    par = p.info.get("parameters", {})
    lines = [f"log: {p.path}", f"trial {p.trial} (trials in the log: {', '.join(map(str, p.trials_in_log))})",
             f"scenario: {p.info.get('scenario')}   seed: {p.info.get('seed')}"]
    if "window_s" in par:
        period = par.get("orbital_period_s", float("nan"))
        lines.append(f"window {par['window_s']:.0f} s, orbital period {period:.0f} s")
    for key, label in (("alpha0_eq1_rad", "alpha_0 (eq. 1)"), ("alpha_k_rad", "alpha_k (eq. 5)"),
                       ("alpha_max_eq10_rad", "alpha_max (eq. 10)")):
        if key in par:
            lines.append(f"{label}: {math.degrees(par[key]):.1f} deg")
    res = p.info.get("result")
    if res:
        lines.append(f"assessor: {res['epochs']} epochs, {res['solutions']} solutions, {res['missed_epochs']} missed")
        for problem in PROBLEMS:
            row = []
            for mode in MODES:
                c = res["cells"][f"{problem}_{mode}"]
                first = "-" if c["first_feasible_s"] < 0 else f"{c['first_feasible_s']:.0f} s"
                row.append(f"{mode} {'yes' if c['success'] else 'no '} (first feasible {first})")
            lines.append(f"  {problem:7s}: " + ", ".join(row))
    if p.fix is not None and p.fix.first_fix_any is not None:
        f_any, f_full = p.fix.first_fix_any, p.fix.first_fix_full
        lines.append(f"time to first fix within {f_any.threshold_m:.0f} m (3-D, truth): {_fmt_s(f_any.time_s)}; "
                     f"full fix: {_fmt_s(f_full.time_s)}")
        lines.append(f"longest outage after the first fix: {_fmt_s(f_any.longest_outage_s)} "
                     f"(full: {_fmt_s(f_full.longest_outage_s)})")
    for what, why in p.missing.items():
        lines.append(f"not drawn: {what}: {why}")
    lines.extend(notes)
    return lines


def draw_info(fig, spec, p: TrialPanels, notes: list[str]) -> None:
    ax = fig.add_subplot(spec)
    ax.set_axis_off()
    text = "\n".join(info_lines(p, notes))
    ax.text(0.0, 1.0, text, ha="left", va="top", fontsize=8.5, family="monospace", transform=ax.transAxes)


def _time_extent(t_s: np.ndarray) -> tuple[float, float]:
    t = _minutes(t_s)
    half = (t[1] - t[0]) / 2 if t.size > 1 else 0.5 / 60
    return float(t[0] - half), float(t[-1] + half)


def draw_channels(fig, spec, p: TrialPanels, sharex=None):
    if _absent(fig, spec, p, "channels", "channels"):
        return None
    c = p.channels
    sub = spec.subgridspec(2, 1, hspace=0.08)
    ax1 = fig.add_subplot(sub[0], sharex=sharex)
    ax2 = fig.add_subplot(sub[1], sharex=ax1)
    x0, x1 = _time_extent(c.t_s)
    n = len(c.sats)
    extent = (x0, x1, n - 0.5, -0.5)
    ax1.imshow(c.state + 1, aspect="auto", interpolation="nearest", extent=extent,
               cmap=ListedColormap(STATE_COLOURS), vmin=-0.5, vmax=len(STATE_COLOURS) - 0.5)
    labels = [sat_label(*s) for s in c.sats]
    step = max(1, n // 40)
    for ax in (ax1, ax2):
        ax.set_yticks(range(0, n, step))
        ax.set_yticklabels(labels[::step], fontsize=6)
    ax1.set_title("Channel state per satellite (fsw channel FSM, channel_status_t)", fontsize=10)
    handles = [Patch(color=STATE_COLOURS[0], ec="k", lw=0.3, label="not on a channel")]
    handles += [Patch(color=STATE_COLOURS[k + 1], label=name) for k, name in CHANNEL_STATES.items()]
    ax1.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    im = ax2.imshow(c.cn0_dbhz, aspect="auto", interpolation="nearest", extent=extent, cmap="viridis",
                    vmin=20, vmax=50)
    ax2.set_title("C/N0 on the channel, dB-Hz", fontsize=10)
    fig.colorbar(im, ax=ax2, pad=0.01, fraction=0.03, label="dB-Hz")
    ax1.tick_params(labelbottom=False)
    ax2.set_xlabel("time since separation, min")
    return ax1


def draw_fix(fig, spec, p: TrialPanels, sharex=None):
    if _absent(fig, spec, p, "fix", "fix status"):
        return None
    f = p.fix
    sub = spec.subgridspec(3, 1, hspace=0.12, height_ratios=[1.1, 1.0, 1.4])
    ax1 = fig.add_subplot(sub[0], sharex=sharex)
    ax2 = fig.add_subplot(sub[1], sharex=ax1)
    ax3 = fig.add_subplot(sub[2], sharex=ax1)
    t = _minutes(f.t_s)
    x0, x1 = _time_extent(f.t_s)
    # Row 0: the problem solved; rows 1-6: feasibility (value 3 = feasible).
    grid = np.zeros((7, t.size))
    grid[0] = f.problem
    grid[1:4] = np.where(f.limited_feasible.T, 3, 0)
    grid[4:7] = np.where(f.full_feasible.T, 3, 0)
    cmap = ListedColormap([PROBLEM_COLOURS[0], PROBLEM_COLOURS[1], PROBLEM_COLOURS[2], "#2ca02c"])
    ax1.imshow(grid, aspect="auto", interpolation="nearest", extent=(x0, x1, 6.5, -0.5), cmap=cmap, vmin=-0.5,
               vmax=3.5)
    ax1.set_yticks(range(7))
    ax1.set_yticklabels(["problem"] + [f"{pr} {m}" for pr in PROBLEMS for m in MODES], fontsize=7)
    ax1.set_title("Fix status: problem solved (none / limited x,y,z / full x,y,z,t) and hot/warm/cold feasibility",
                  fontsize=10)
    ax1.legend(handles=[Patch(color=PROBLEM_COLOURS[1], label="limited fix"),
                        Patch(color=PROBLEM_COLOURS[2], label="full fix"),
                        Patch(color="#2ca02c", label="feasible")],
               loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    ax2.step(t, f.num_used, where="mid", color="k", lw=0.8, label="satellites used")
    ax2.set_ylabel("used", fontsize=8)
    ax2.set_ylim(bottom=0)
    ax2b = ax2.twinx()
    if np.isfinite(f.gdop).any():
        ax2b.semilogy(t, f.gdop, ".", ms=2, color="#9467bd", label="GDOP")
    ax2b.set_ylabel("GDOP", fontsize=8, color="#9467bd")
    ax2.legend(loc="upper left", fontsize=8, frameon=False)
    if f.error_3d_m is None:
        _missing(ax3, "3-D error", p.missing.get("fix error", "no truth"))
    else:
        e = f.error_3d_m
        for prob, colour, name in ((1, PROBLEM_COLOURS[1], "limited fix"), (2, PROBLEM_COLOURS[2], "full fix")):
            sel = (f.problem == prob) & np.isfinite(e)
            if sel.any():
                ax3.semilogy(t[sel], e[sel], ".", ms=2.5, color=colour, label=name, rasterized=True)
        ax3.axhline(f.full_threshold_m, color="#08519c", lw=0.8, ls="--",
                    label=f"full threshold {f.full_threshold_m:.0f} m")
        ax3.axhline(f.limited_threshold_m, color="#6baed6", lw=0.8, ls="--",
                    label=f"limited threshold {f.limited_threshold_m:.0f} m")
        for ff, colour, name in ((f.first_fix_any, "#d62728", "first fix"), (f.first_fix_full, "#8c2d04",
                                                                              "first full fix")):
            if ff is not None and ff.time_s is not None:
                ax3.axvline((ff.time_s + (p.info.get("t0_s") or 0.0)) / 60.0, color=colour, lw=1.0,
                            label=f"{name} within {ff.threshold_m:.0f} m: {ff.time_s:.0f} s")
        ax3.set_ylabel("3-D error vs truth, m", fontsize=8)
        ax3.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    ax1.tick_params(labelbottom=False)
    ax2.tick_params(labelbottom=False)
    ax3.set_xlabel("time since separation, min")
    ax3.set_xlim(x0, x1)
    return ax1


def draw_attitude(fig, spec, p: TrialPanels, sharex=None):
    if _absent(fig, spec, p, "attitude", "attitude"):
        return None
    a = p.attitude
    ax = fig.add_subplot(spec, sharex=sharex)
    t = _minutes(a.t_s)
    if a.angle_to_momentum_deg is not None:
        ax.plot(t, a.angle_to_momentum_deg, color="#1f77b4", lw=0.9, label="antenna axis to angular momentum")
    ax.plot(t, a.angle_of_attack_deg, color="#ff7f0e", lw=0.9, label="antenna axis to velocity (air-relative)")
    ax.plot(t, a.angle_to_velocity_deg, color="#ffbb78", lw=0.6, ls="--", label="antenna axis to inertial velocity")
    if a.alpha_k_deg is not None:
        ax.axhline(a.alpha_k_deg, color="#1f77b4", ls=":", lw=1.4,
                   label=f"alpha_k = {a.alpha_k_deg:.1f} deg (eq. 5: spin, cone about H)")
    if a.alpha_max_deg is not None:
        ax.axhline(a.alpha_max_deg, color="#ff7f0e", ls=":", lw=1.4,
                   label=f"alpha_max = {a.alpha_max_deg:.1f} deg (eq. 10: aero bound)")
    if a.alpha0_deg is not None:
        ax.plot([0.0], [a.alpha0_deg], "kv", ms=6, label=f"alpha_0 = {a.alpha0_deg:.1f} deg (eq. 1)")
    ax.set_ylim(0, 180)
    ax.set_yticks([0, 30, 60, 90, 120, 150, 180])
    ax.set_ylabel("angle, deg", fontsize=8)
    ax.set_xlabel("time since separation, min")
    ax.set_title("Attitude: the antenna axis (body +x) against the laws' bounds", fontsize=10)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    return ax


# --------------------------------------------------------------------------------------------- pages
def page_figure(p: TrialPanels, notes: list[str]):
    fig = Figure(figsize=(17, 24))
    outer = fig.add_gridspec(4, 1, height_ratios=[6.5, 5.5, 6.0, 3.0], hspace=0.25, left=0.06, right=0.80,
                             top=0.96, bottom=0.03)
    top = outer[0].subgridspec(1, 2, width_ratios=[1.0, 1.6], wspace=0.12)
    draw_sky(fig, top[0], p)
    draw_info(fig, top[1], p, notes)
    ax = draw_channels(fig, outer[1], p)
    ax = draw_fix(fig, outer[2], p, sharex=ax) or ax
    draw_attitude(fig, outer[3], p, sharex=ax)
    fig.suptitle(f"SepNav trial {p.trial}: {p.info.get('scenario') or os.path.basename(p.path)}", fontsize=14)
    return fig


def panel_figures(p: TrialPanels) -> list[tuple[str, object]]:
    """The page's panels one figure each, for the HTML page."""
    out = []
    for title, size, draw in (("Sky in the antenna frame", (11, 7.5), draw_sky),
                              ("Channels", (15, 8), draw_channels),
                              ("Fix status", (15, 8), draw_fix),
                              ("Attitude", (15, 4.5), draw_attitude)):
        fig = Figure(figsize=size)
        spec = fig.add_gridspec(1, 1, left=0.07, right=0.72 if draw is not draw_sky else 0.55, top=0.92,
                                bottom=0.1)[0]
        draw(fig, spec, p)
        out.append((title, fig))
    return out


def _png_bytes(fig, dpi: int) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()


def write_png(p: TrialPanels, notes: list[str], out: str, dpi: int = 80) -> None:
    fig = page_figure(p, notes)
    fig.savefig(out, dpi=dpi)


def write_html(p: TrialPanels, notes: list[str], out: str, dpi: int = 90) -> None:
    parts = ["<!DOCTYPE html>", "<html><head><meta charset='utf-8'>",
             f"<title>SepNav trial {p.trial}</title>",
             "<style>body{font-family:sans-serif;margin:2em;max-width:1500px}"
             "pre{background:#f6f8fa;padding:1em}img{max-width:100%}</style></head><body>",
             f"<h1>SepNav trial {p.trial}: {html.escape(str(p.info.get('scenario')))}</h1>",
             "<pre>" + html.escape("\n".join(info_lines(p, notes))) + "</pre>"]
    for title, fig in panel_figures(p):
        data = base64.b64encode(_png_bytes(fig, dpi)).decode("ascii")
        parts.append(f"<h2>{html.escape(title)}</h2><img alt='{html.escape(title)}' "
                     f"src='data:image/png;base64,{data}'>")
    parts.append("</body></html>")
    pathlib.Path(out).write_text("\n".join(parts) + "\n", encoding="utf-8")


# --------------------------------------------------------------------------------------------- campaigns
def fnv1a64(text: str) -> str:
    """The campaign's scenario fingerprint (sim/campaign: FNV-1a 64 of the scenario text), as 16 hex digits."""
    h = 0xCBF29CE484222325
    for b in text.encode("utf-8"):
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


def campaign_setup(folder: pathlib.Path) -> tuple[int, str | None, str]:
    """(seed, scenario text or None for the defaults, scenario name) of a campaign folder.

    summary.json keeps the scenario's text; a folder without it yet (a campaign still running) has campaign.json,
    whose scenario file must still have the recorded fingerprint.
    """
    summary, manifest = folder / "summary.json", folder / "campaign.json"
    if summary.is_file():
        s = json.loads(summary.read_text())
        sc = s.get("scenario", {})
        name = sc.get("file", "defaults")
        text = sc.get("text")
        if "seed" not in s or text is None:
            raise PlotTrialError(f"{summary}: no 'seed' or 'scenario.text'")
        return int(s["seed"]), (None if name == "defaults" and text == "" else text), name
    if manifest.is_file():
        m = json.loads(manifest.read_text())
        name = m.get("scenario_file", "defaults")
        if name == "defaults":
            return int(m["seed"]), None, name
        try:
            text = pathlib.Path(name).read_text()
        except OSError as exc:
            raise PlotTrialError(f"{manifest}: scenario file {name}: {exc.strerror}") from exc
        if fnv1a64(text) != m.get("scenario_fnv1a64"):
            raise PlotTrialError(f"{manifest}: scenario file {name} changed since the campaign ran "
                                 f"(fingerprint {fnv1a64(text)}, campaign {m.get('scenario_fnv1a64')})")
        return int(m["seed"]), text, name
    raise PlotTrialError(f"{folder}: not a campaign folder (no summary.json or campaign.json)")


def campaign_row(folder: pathlib.Path, trial: int) -> dict | None:
    path = folder / "trials.csv"
    if not path.is_file():
        return None
    with path.open(newline="") as f:
        for row in csv.DictReader(f):
            if row.get("trial") == str(trial):
                return row
    return None


def _mode_config(scenario_text: str | None) -> str:
    """fsw config lines for the campaign's [campaign] hot/warm/cold thresholds (the runner gives them to the fsw)."""
    if not scenario_text:
        return ""
    camp = tomllib.loads(scenario_text).get("campaign", {})
    keys = ("hot_s", "warm_s", "cold_s")
    if not any(k in camp for k in keys):
        return ""
    defaults = {"hot_s": 30.0, "warm_s": 90.0, "cold_s": 180.0}
    return "".join(f"{k} = {float(camp.get(k, defaults[k]))!r}\n" for k in keys)


# trial_result_t's time to first fix (plot_trial_data's result "first_fix") by its trials.csv column.
FIRST_FIX_COLUMNS = {"threshold_m": "sil_first_fix_threshold_m", "any_s": "sil_first_fix_any_s",
                     "full_s": "sil_first_fix_full_s", "longest_outage_any_s": "sil_longest_outage_any_s",
                     "longest_outage_full_s": "sil_longest_outage_full_s"}


def compare_with_row(panels: TrialPanels, row: dict | None) -> list[str]:
    """Notes comparing the rerun's trial_result_t with the campaign's row (six outcomes, first-feasible times, the
    time to first fix and longest outage)."""
    res = panels.info.get("result")
    if row is None or not row.get("sil_limited_hot"):
        return ["campaign row: none with SIL columns for this trial (not run yet, or a cone-only campaign)"]
    if res is None:
        return ["campaign row: the rerun logged no trial_result_t to compare"]
    diffs = []
    for problem in PROBLEMS:
        for mode in MODES:
            c = res["cells"][f"{problem}_{mode}"]
            want_ok = row[f"sil_{problem}_{mode}"] == "1"
            want_first = float(row[f"sil_first_feasible_{problem}_{mode}_s"])
            if c["success"] != want_ok or c["first_feasible_s"] != want_first:
                diffs.append(f"{problem} {mode}: rerun {c['success']}/{c['first_feasible_s']} s, "
                             f"campaign {want_ok}/{want_first} s")
    # A trial the campaign stopped once decided (issue 15.2, sil_stopped_at_s >= 0) has its longest outage counted
    # up to the stop only; the rerun runs the whole window.
    stopped = bool(row.get("sil_stopped_at_s")) and float(row["sil_stopped_at_s"]) >= 0.0
    for key, col in FIRST_FIX_COLUMNS.items():
        if stopped and key.startswith("longest_outage"):
            continue
        # an empty cell: the campaign's trial lost its trial_result_t (invalid), nothing to compare
        if row.get(col) and float(row[col]) != res["first_fix"][key]:
            diffs.append(f"{col}: rerun {res['first_fix'][key]}, campaign {row[col]}")
    if diffs:
        return ["WARNING: the rerun differs from the campaign's row (another code version or fsw config?): "
                + "; ".join(diffs)]
    note = "campaign row: the rerun's six outcomes, first-feasible times and time to first fix equal trials.csv"
    if stopped:
        note += (f" (the campaign stopped this trial at {float(row['sil_stopped_at_s']):g} s, once decided: its longest"
                 " outage covers the epochs run and is not compared)")
    return [note]


def rerun_campaign_trial(folder: pathlib.Path, trial: int, build: pathlib.Path, log: pathlib.Path,
                         fsw_config: str | None = None) -> None:
    """Run trial `trial` of the campaign again through `sepnav sil` (in-process), logging it to `log`."""
    seed, text, name = campaign_setup(folder)
    sepnav = build / "bin" / "sepnav"
    if not os.access(sepnav, os.X_OK):
        raise PlotTrialError(f"{sepnav}: not built (make all, or --build DIR)")
    log.parent.mkdir(parents=True, exist_ok=True)
    argv = [str(sepnav), "sil", "--seed", str(seed), "--first-trial", str(trial), "--trials", "1",
            "--log", str(log), "--json", "--reference-every", "0"]
    with tempfile.TemporaryDirectory(prefix="plot_trial_") as tmp:
        if text is not None:
            scen = pathlib.Path(tmp) / (pathlib.Path(name).stem + ".toml")
            scen.write_text(text)
            argv += ["--scenario", str(scen)]
        modes = _mode_config(text)
        if modes or fsw_config:
            conf = pathlib.Path(tmp) / "fsw.conf"
            base = pathlib.Path(fsw_config).read_text() if fsw_config else ""
            conf.write_text(base + ("\n" if base and not base.endswith("\n") else "") + modes)
            argv += ["--fsw-config", str(conf)]
        if log.exists():
            log.unlink()
        run = subprocess.run(argv, capture_output=True, text=True)
        if run.returncode != 0:
            raise PlotTrialError(f"sepnav sil (trial {trial} of {folder}) exited {run.returncode}: "
                                 f"{run.stderr.strip()[-800:]}")


# --------------------------------------------------------------------------------------------- command line
def default_build() -> pathlib.Path:
    return pathlib.Path(os.environ.get("SEPNAV_BUILD", ROOT / "build"))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="plot_trial", description=__doc__.split("\n\n")[0])
    ap.add_argument("source", help="an LCM log, or a campaign folder (with --trial)")
    ap.add_argument("--trial", type=int, help="trial index (a log: default its first trial; a campaign: required)")
    ap.add_argument("--out", help="the PNG page")
    ap.add_argument("--html", help="a self-contained HTML page with the same panels")
    ap.add_argument("--threshold", type=float,
                    help="3-D error (m) of the time to first fix (default: the trial's first_fix_threshold_m, 100 m)")
    ap.add_argument("--build", type=pathlib.Path, default=default_build(), help="build tree (campaign reruns)")
    ap.add_argument("--keep-log", type=pathlib.Path, help="campaign: keep the rerun's LCM log here")
    ap.add_argument("--fsw-config", help="campaign: the fsw config file the campaign ran with")
    ap.add_argument("--dpi", type=int, default=80, help="PNG resolution (default 80: 1360 x 1920 pixels)")
    ap.add_argument("--json", action="store_true", help="print the page's numbers (times to first fix) as JSON")
    args = ap.parse_args(argv)
    if not args.out and not args.html:
        ap.error("give --out PAGE.png and/or --html PAGE.html")
    src = pathlib.Path(args.source)
    notes: list[str] = []
    try:
        if src.is_dir():
            if args.trial is None:
                ap.error(f"{src} is a campaign folder: give --trial N")
            with tempfile.TemporaryDirectory(prefix="plot_trial_log_") as tmp:
                log = args.keep_log or pathlib.Path(tmp) / f"trial{args.trial}.lcmlog"
                rerun_campaign_trial(src, args.trial, args.build, log, args.fsw_config)
                panels = trial_panels(str(log), args.trial, args.threshold)
                notes.append(f"campaign {src}, trial {args.trial}: run again through sepnav sil"
                             + (f", log kept in {log}" if args.keep_log else ""))
                notes += compare_with_row(panels, campaign_row(src, args.trial))
        elif src.is_file():
            panels = trial_panels(str(src), args.trial, args.threshold)
        else:
            raise PlotTrialError(f"{src}: no such log file or campaign folder")
        if args.out:
            write_png(panels, notes, args.out, args.dpi)
        if args.html:
            write_html(panels, notes, args.html)
    except (TrialLogError, PlotTrialError, OSError, ValueError) as exc:
        print(f"plot_trial: {exc}", file=sys.stderr)
        return 1
    for what, why in panels.missing.items():
        print(f"plot_trial: not drawn: {what}: {why}", file=sys.stderr)
    for n in notes:
        print(f"plot_trial: {n}", file=sys.stderr)
    if args.json:
        f = panels.fix
        out = {"trial": panels.trial, "missing": panels.missing, "notes": notes}
        if f is not None and f.first_fix_any is not None:
            out["first_fix_s"] = f.first_fix_any.time_s
            out["first_full_fix_s"] = f.first_fix_full.time_s
            out["longest_outage_s"] = f.first_fix_any.longest_outage_s
            out["threshold_m"] = f.first_fix_any.threshold_m
        print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())

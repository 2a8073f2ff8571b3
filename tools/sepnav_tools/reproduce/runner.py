"""Running sepnav and reading its outputs, with clear errors (file and field named, no traceback)."""

import csv
import dataclasses
import hashlib
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time
import tomllib


class ReproduceError(Exception):
    """A problem with the tool's inputs: printed as one line, exit status 2."""


def log(msg):
    print(f"[reproduce {time.strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


def find_sepnav(build):
    exe = pathlib.Path(build) / "bin" / "sepnav"
    if not exe.is_file() or not os.access(exe, os.X_OK):
        raise ReproduceError(
            f"sepnav binary not found or not executable: {exe} (run `make all` first, or pass --build)"
        )
    return exe


def run_cmd(args, what):
    """Run sepnav; its stdout on success, ReproduceError with its stderr tail on failure."""
    try:
        p = subprocess.run([str(a) for a in args], capture_output=True, text=True, check=False)
    except OSError as e:
        raise ReproduceError(f"{what}: cannot start {args[0]}: {e}") from None
    if p.returncode != 0:
        tail = (p.stderr or p.stdout).strip().splitlines()[-5:]
        raise ReproduceError(
            f"{what}: {' '.join(str(a) for a in args[:3])} ... exited {p.returncode}: " + " | ".join(tail)
        )
    return p.stdout


def parse_json(text, name):
    try:
        return json.loads(text[text.index("{") :] if "{" in text else text)
    except (ValueError, json.JSONDecodeError) as e:
        raise ReproduceError(f"{name}: not valid JSON ({e})") from None


def field(obj, path, name):
    """obj['a']['b'] for path 'a.b', ReproduceError naming the file and the field when it is missing."""
    cur = obj
    for part in path.split("."):
        if not isinstance(cur, dict) or part not in cur:
            raise ReproduceError(f"{name}: field '{path}' missing")
        cur = cur[part]
    return cur


def number(obj, path, name):
    v = field(obj, path, name)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ReproduceError(f"{name}: field '{path}' is not a number ({v!r})")
    return float(v)


# ---------------------------------------------------------------------------------------------- scenarios
def load_toml(path):
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except OSError as e:
        raise ReproduceError(f"{path}: cannot read scenario ({e.strerror})") from None
    except tomllib.TOMLDecodeError as e:
        raise ReproduceError(f"{path}: not valid TOML ({e})") from None


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    raise ReproduceError(f"scenario value {v!r}: unsupported type {type(v).__name__}")


def scenario_text(base, overrides, comment):
    """TOML text of a base scenario (dict of sections) with overrides {section: {key: value}} applied."""
    merged = {s: dict(kv) for s, kv in base.items()}
    for s, kv in overrides.items():
        merged.setdefault(s, {}).update(kv)
    lines = [f"# {line}" for line in comment.splitlines()] + ["# Written by tools/sepnav_tools/reproduce."]
    for s in sorted(merged):
        lines.append("")
        lines.append(f"[{s}]")
        for k in sorted(merged[s]):
            lines.append(f"{k} = {_toml_value(merged[s][k])}")
    return "\n".join(lines) + "\n"


def binary_key(exe):
    """Identity of the sepnav binary: a hash of its bytes. It is part of every cache key, so a rebuilt sepnav (any
    change of the code, or of the version its configure recorded) computes every run again instead of reusing
    numbers an older program made."""
    h = hashlib.sha256()
    try:
        with open(exe, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
    except OSError as e:
        raise ReproduceError(f"{exe}: cannot read the sepnav binary ({e.strerror})") from None
    return h.hexdigest()[:16]


def text_key(*parts):
    h = hashlib.sha256()
    for p in parts:
        h.update(str(p).encode())
        h.update(b"\0")
    return h.hexdigest()[:12]


# ---------------------------------------------------------------------------------------------- campaigns
def read_summary(folder):
    name = pathlib.Path(folder) / "summary.json"
    try:
        text = name.read_text()
    except OSError as e:
        raise ReproduceError(f"{name}: cannot read campaign summary ({e.strerror})") from None
    s = parse_json(text, str(name))
    number(s, "trials", str(name))
    return s


def read_csv(path):
    path = pathlib.Path(path)
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise ReproduceError(f"{path}: cannot read ({e.strerror})") from None
    return rows


def column(rows, name, path):
    """A numeric column of CSV rows (empty cells dropped); ReproduceError naming file and column."""
    if not rows:
        raise ReproduceError(f"{path}: no data rows")
    if name not in rows[0]:
        raise ReproduceError(f"{path}: column '{name}' missing")
    out = []
    for i, r in enumerate(rows):
        v = r[name]
        if v == "" or v is None:
            continue
        try:
            out.append(float(v))
        except ValueError:
            raise ReproduceError(f"{path}: row {i + 2}, column '{name}': not a number ({v!r})") from None
    return out


def _has_first_fix(folder):
    """Does a cached campaign's summary.json carry the SIL's time to first fix (and its CDF file)?"""
    try:
        s = json.loads((pathlib.Path(folder) / "summary.json").read_text())
    except (OSError, ValueError):
        return True  # unreadable: campaign_result reports it with the file named
    sil = s.get("estimators", {}).get("sil", {}) if isinstance(s, dict) else {}
    return "first_fix" in sil and (pathlib.Path(folder) / "first_fix_cdf.csv").is_file()


def _seconds(done):
    """Compute time recorded in a run folder's 'done' marker (0 when unreadable)."""
    try:
        return float(done.read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return 0.0


def _has_cone_memo(exe):
    """Does this sepnav's campaign take --cone-memo? (Its help text lists the option.)"""
    try:
        p = subprocess.run([str(exe), "campaign", "--help"], capture_output=True, text=True, check=False)
    except OSError:
        return False
    return "--cone-memo" in p.stdout


@dataclasses.dataclass
class RunTiming:
    name: str
    seconds: float  # what the run took when it was computed
    cached: bool  # taken from the cache by this invocation


@dataclasses.dataclass
class Dispersion:
    """`sepnav dispersion --json` output and its per-sample CSV rows."""

    summary: dict
    rows: list


class Runner:
    """Runs sepnav campaigns and dispersions into cached folders under build/reproduce/."""

    def __init__(self, build, cache, jobs=2, seed=1):
        self.exe = find_sepnav(build)
        self.binary = binary_key(self.exe)
        self.cache = pathlib.Path(cache)
        self.jobs = jobs
        self.seed = seed
        self.scenarios = self.cache / "scenarios"
        self.runs = self.cache / "runs"
        # The cone memo (sim/campaign/cone_memo.hpp): runs that share trials' geometry (the aerodynamic cases' grid
        # points, sensitivity rows that change only the atmosphere or the success test) compute it once. One folder
        # per sepnav binary, like the runs themselves.
        # (A binary from before the memo, as tools/bench/reproduce_bench.sh runs for its before/after pairs, has no
        # --cone-memo: it runs without one.)
        self.cone_memo = self.cache / "cone-memo" / self.binary if _has_cone_memo(self.exe) else None
        self.scenarios.mkdir(parents=True, exist_ok=True)
        self.runs.mkdir(parents=True, exist_ok=True)
        self.timings = []  # [RunTiming]

    def campaign(self, name, text, trials, estimator="cone"):
        """Run (or reuse) a campaign of this scenario text; returns its folder."""
        key = text_key(text, trials, self.seed, estimator, self.binary)
        scen = self.scenarios / f"{name}-{key}.toml"
        out = self.runs / f"{name}-{estimator}-{trials}-{key}"
        if (out / "summary.json").is_file() and (out / "done").is_file():
            if estimator != "cone" and not _has_first_fix(out):
                # A SIL run cached before the time to first fix (issue 14): its trials.csv lacks the columns and
                # sepnav refuses to resume it, so it runs again from an empty folder.
                log(f"campaign {name}: cached before the time to first fix ({out.name}): running it again")
                shutil.rmtree(out)
            else:
                self.timings.append(RunTiming(f"{name} ({estimator}, {trials})", _seconds(out / "done"), True))
                return out
        scen.write_text(text)
        log(f"campaign {name}: {trials} trials, estimator {estimator}, seed {self.seed} -> {out.name}")
        t0 = time.monotonic()
        run_cmd(
            [
                self.exe,
                "campaign",
                "--scenario",
                scen,
                "--trials",
                trials,
                "--jobs",
                self.jobs,
                "--seed",
                self.seed,
                "--out",
                out,
                "--estimator",
                estimator,
                *(["--cone-memo", self.cone_memo] if self.cone_memo else []),
                "--json",
                "--quiet",
            ],
            f"campaign {name}",
        )
        dt = time.monotonic() - t0
        (out / "done").write_text(f"{dt:.1f}\n")
        self.timings.append(RunTiming(f"{name} ({estimator}, {trials})", dt, False))
        log(f"campaign {name}: done in {dt:.1f} s")
        return out

    def dispersion(self, name, args, samples):
        """sepnav dispersion with --samples-csv; returns a Dispersion (json summary, rows of samples), cached."""
        key = text_key(" ".join(map(str, args)), samples, self.seed, self.binary)
        out = self.runs / f"dispersion-{name}-{samples}-{key}"
        out.mkdir(parents=True, exist_ok=True)
        jpath, cpath = out / "summary.json", out / "samples.csv"
        done = out / "done"
        if not (jpath.is_file() and cpath.is_file() and done.is_file()):
            t0 = time.monotonic()
            text = run_cmd(
                [
                    self.exe,
                    "dispersion",
                    *args,
                    "--samples",
                    samples,
                    "--seed",
                    self.seed,
                    "--samples-csv",
                    cpath,
                    "--json",
                ],
                f"dispersion {name}",
            )
            jpath.write_text(text)
            dt = time.monotonic() - t0
            done.write_text(f"{dt:.1f}\n")
            self.timings.append(RunTiming(f"dispersion {name} ({samples})", dt, False))
        else:
            self.timings.append(RunTiming(f"dispersion {name} ({samples})", _seconds(done), True))
        return Dispersion(parse_json(jpath.read_text(), str(jpath)), read_csv(cpath))

    def table1(self, atmosphere):
        text = run_cmd([self.exe, "table1", "--atmosphere", atmosphere, "--json"], f"table1 {atmosphere}")
        return parse_json(text, f"sepnav table1 --atmosphere {atmosphere}")

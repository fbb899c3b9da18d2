"""`zumotwin calibrate CAL.yaml --out DIR [-j N] [--resume] [--storage URL]`.

Fits the unknowns a calibration file names to the hardware's trials (Table I) with optuna: one
optuna trial is one evaluation, a candidate {key: value} run on the whole design (robot counts x
trials, common random numbers: the same seeds for every candidate) by `zumotwin experiment` into
DIR/evals/<candidate hash>/. docs/calibration.md is the user's page; this module's parts:

- the calibration file (load_cal) and the register it draws its ranges from;
- the study: optuna storage (SQLite in DIR by default, any optuna URL, or journal:FILE), its
  sampler, and the bookkeeping that makes a killed or parallel calibration evaluate no candidate
  twice (a lock per candidate, a lock per live worker, stale trials re-enqueued);
- the confirmation: the best candidates re-evaluated on fresh seeds, which measures the twin's
  trial noise and picks the winner on data the search did not see;
- the outputs: evaluations.csv, best_profile.yaml, convergence.png, importance.csv, report.md.
"""

import argparse
import contextlib
import csv
import datetime
import fcntl
import hashlib
import io
import json
import math
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import yaml

from zumotwin import objective as obj
from zumotwin import evaluate, register
from zumotwin.common import InputError, main_guard, write_atomic

REPO = Path(__file__).resolve().parents[2]
DEFAULT_REGISTER = "worlds/calibration/unknowns.yaml"
DEFAULT_HARDWARE = "worlds/calibration/table1.yaml"
CAL_KEYS = {
    "name", "register", "hardware", "world", "profile", "set", "unknowns", "objective", "fit_counts",
    "trials", "seed", "duration", "budget", "sampler", "confirm", "orbit_check", "start",
}
SAMPLERS = ("tpe", "qmc")
VALIDATION_SEEDS = (1, 4)  # base seeds of worlds/experiments/*.yaml's validation studies
TRIALS_PER_BUDGET = 20  # asks allowed per evaluation of budget before the sampler is called stuck


# ----------------------------------------------------------------------------------------------
# The calibration file


def _resolve(path, base):
    """A path from a file: absolute, or relative to the repository (as worlds/ paths are)."""
    p = Path(path)
    if p.is_absolute():
        return p
    for root in (Path.cwd(), REPO):
        if (root / p).exists():
            return (root / p).resolve()
    return (base.parent / p).resolve()


def _whole(value, path, field, low):
    if not isinstance(value, int) or isinstance(value, bool) or value < low:
        raise InputError(path, field, f"a whole number >= {low}, got {value!r}")
    return value


def _register_entries(path):
    """{key: entry} of the register of unknowns (zumotwin.register checks it)."""
    return {e["key"]: e for e in register.load(str(path))}


def _read_yaml(path, what):
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except OSError as e:
        raise InputError(str(path), "file", f"cannot read {what}: {e.strerror}")
    except yaml.YAMLError as e:
        raise InputError(str(path), "file", f"not YAML: {str(e).splitlines()[0]}")


def load_cal(path):
    """The calibration file, checked whole before anything runs (exit 2 on the first fault)."""
    path = Path(path)
    doc = _read_yaml(path, "the calibration file")
    p = str(path)
    if not isinstance(doc, dict):
        raise InputError(p, "file", "a YAML map (docs/calibration.md)")
    for k in doc:
        if k not in CAL_KEYS:
            raise InputError(p, k, f"unknown key (one of {', '.join(sorted(CAL_KEYS))})")
    cal = {"file": path.resolve(), "name": doc.get("name", path.stem)}
    if not isinstance(cal["name"], str) or not cal["name"]:
        raise InputError(p, "name", "a non-empty study name")

    cal["world"] = _resolve(doc.get("world", "worlds/line.yaml"), path)
    if not cal["world"].is_file():
        raise InputError(p, "world", f"an existing world file, got {doc.get('world')}")
    hw_path = _resolve(doc.get("hardware", DEFAULT_HARDWARE), path)
    cal["hardware_file"] = hw_path
    cal["hardware"] = obj.load_hardware(str(hw_path))
    reg_path = _resolve(doc.get("register", DEFAULT_REGISTER), path)
    if not reg_path.is_file():
        raise InputError(p, "register", f"an existing register file, got {reg_path}")
    cal["register_file"] = reg_path
    registered = _register_entries(reg_path)

    # The default world runs the Table I design's fixed keys (worlds/experiments/hardware.yaml).
    # Told by content, so a checkout's own line.yaml counts whichever tree runs the code.
    default_world = cal["world"].read_bytes() == (REPO / "worlds/line.yaml").read_bytes()
    fixed = dict(evaluate.table_i_set()[0]) if default_world else {}
    overlay = {}
    if "profile" in doc:
        prof = _resolve(doc["profile"], path)
        overlay = _read_yaml(prof, "the profile")
        if not isinstance(overlay, dict):
            raise InputError(str(prof), "file", "a map of dotted world keys")
        cal["profile"] = prof
    sets = doc.get("set", {}) or {}
    if not isinstance(sets, dict):
        raise InputError(p, "set", "a map of dotted world keys to values")

    unknowns = doc.get("unknowns")
    if isinstance(unknowns, list):
        unknowns = {k: None for k in unknowns}
    if not isinstance(unknowns, dict) or not unknowns:
        raise InputError(p, "unknowns", "a list of register keys, or a map key -> {range|choices}")
    cal["unknowns"] = []
    for key, spec in unknowns.items():
        field = f"unknowns.{key}"
        if key not in registered:
            raise InputError(p, field, f"not in the register {reg_path.name}")
        if key in sets or key in fixed:
            raise InputError(p, field, "also fixed by set: fit it or fix it, not both")
        cal["unknowns"].append(register.narrow(registered[key], spec, p, field))
    cal["entries"] = [registered[u["key"]] for u in cal["unknowns"]]
    # The profile is the base every candidate starts from: its fitted keys are the candidate's.
    fitted = {u["key"] for u in cal["unknowns"]}
    cal["profile_values"] = {k: v for k, v in overlay.items() if k not in fitted}
    fixed.update(cal["profile_values"])
    fixed.update(sets)
    cal["set"] = fixed
    cal["start"] = _start(doc, overlay, cal["unknowns"], p)

    cal["objective"] = doc.get("objective", "nll")
    if cal["objective"] not in obj.OBJECTIVES:
        raise InputError(p, "objective", f"one of {', '.join(obj.OBJECTIVES)}, got "
                         f"{cal['objective']!r}")
    hw_counts = list(cal["hardware"]["counts"])
    cal["counts"] = hw_counts
    fit = doc.get("fit_counts", hw_counts)
    if not isinstance(fit, list) or not fit:
        raise InputError(p, "fit_counts", "a list of the hardware file's robot counts")
    for i, c in enumerate(fit):
        if c not in hw_counts:
            raise InputError(p, f"fit_counts[{i}]", f"one of the hardware's counts {hw_counts}")
    cal["fit_counts"] = list(fit)
    cal["trials"] = _whole(doc.get("trials", 4), p, "trials", 2)
    cal["seed"] = _whole(doc.get("seed", 1000), p, "seed", 0)
    if cal["seed"] in VALIDATION_SEEDS:
        raise InputError(p, "seed", f"{cal['seed']} is a validation study's seed "
                         f"({VALIDATION_SEEDS}): the fit must not see the validation's trials")
    d = doc.get("duration", cal["hardware"]["duration"])
    if not isinstance(d, (int, float)) or isinstance(d, bool) or d <= 0:
        raise InputError(p, "duration", "a trial length in s > 0")
    cal["duration"] = float(d)
    cal["budget"] = _whole(doc.get("budget"), p, "budget", 1) if "budget" in doc else \
        _whole(None, p, "budget", 1)

    s = doc.get("sampler", {}) or {}
    if not isinstance(s, dict):
        raise InputError(p, "sampler", "a map {type: tpe|qmc, seed, startup}")
    for k in s:
        if k not in ("type", "seed", "startup"):
            raise InputError(p, f"sampler.{k}", "unknown key (type, seed, startup)")
    cal["sampler"] = {
        "type": s.get("type", "tpe"),
        "seed": _whole(s.get("seed", 0), p, "sampler.seed", 0),
        "startup": _whole(s.get("startup", max(2, min(10, cal["budget"] // 3))), p,
                          "sampler.startup", 1),
    }
    if cal["sampler"]["type"] not in SAMPLERS:
        raise InputError(p, "sampler.type", f"one of {', '.join(SAMPLERS)}")

    c = doc.get("confirm", {}) or {}
    if not isinstance(c, dict):
        raise InputError(p, "confirm", "a map {candidates, trials, seed}")
    for k in c:
        if k not in ("candidates", "trials", "seed"):
            raise InputError(p, f"confirm.{k}", "unknown key (candidates, trials, seed)")
    cal["confirm"] = {
        "candidates": _whole(c.get("candidates", 3), p, "confirm.candidates", 0),
        "trials": _whole(c.get("trials", 2 * cal["trials"]), p, "confirm.trials", 2),
        "seed": _whole(c.get("seed", cal["seed"] + 1), p, "confirm.seed", 0),
    }
    if cal["confirm"]["seed"] == cal["seed"] or cal["confirm"]["seed"] in VALIDATION_SEEDS:
        raise InputError(p, "confirm.seed", "fresh seeds: neither the calibration's seed nor a "
                         f"validation study's {VALIDATION_SEEDS}")
    oc = doc.get("orbit_check", default_world)
    if not isinstance(oc, bool):
        raise InputError(p, "orbit_check", "true or false")
    cal["orbit_check"] = oc
    cal["hash"] = _cal_hash(cal)
    return cal


def _start(doc, overlay, unknowns, p):
    """The first candidate, {key: value}: `start: profile` takes the profile's value of every
    fitted key, a map names them; each inside its fitted range. None: the sampler starts."""
    if "start" not in doc:
        return None
    spec = doc["start"]
    if spec == "profile":
        if not overlay:
            raise InputError(p, "start", "'profile' needs a profile: key")
        spec = {u["key"]: overlay.get(u["key"]) for u in unknowns}
    if not isinstance(spec, dict):
        raise InputError(p, "start", "'profile' or a map of every fitted unknown to its value")
    keys = [u["key"] for u in unknowns]
    for k in spec:
        if k not in keys:
            raise InputError(p, f"start.{k}", "not one of the fitted unknowns")
    for u in unknowns:
        v = spec.get(u["key"])
        if v is None:
            raise InputError(p, f"start.{u['key']}", "no value (the start names every fitted "
                             "unknown)")
        if not register.inside(u, v):
            dom = u["choices"] if u["kind"] == "choice" else u["range"]
            raise InputError(p, f"start.{u['key']}", f"{v!r} outside the fitted {dom}")
    return {u["key"]: spec[u["key"]] for u in unknowns}


def hold_out(cal, robots):
    """Leave one robot count out: the fit sees the others, the report predicts this one."""
    if robots not in cal["counts"]:
        raise InputError("command line", "--hold-out",
                         f"one of the hardware's robot counts {cal['counts']}, got {robots}")
    cal["fit_counts"] = [c for c in cal["counts"] if c != robots]
    cal["name"] = f"{cal['name']}-without-{robots}"
    cal["hash"] = _cal_hash(cal)


def _cal_hash(cal):
    """What the study's results depend on: a resume with another file is refused."""
    keep = {k: cal[k] for k in ("unknowns", "objective", "fit_counts", "trials", "seed",
                                "duration", "set", "counts")}
    keep["world"] = hashlib.sha256(cal["world"].read_bytes()).hexdigest()
    keep["hardware"] = cal["hardware"]
    return hashlib.sha256(json.dumps(keep, sort_keys=True, default=str).encode()).hexdigest()[:16]


# ----------------------------------------------------------------------------------------------
# Evaluations: a candidate on the design, through `zumotwin experiment`


def candidate_hash(params):
    return hashlib.sha256(json.dumps(params, sort_keys=True).encode()).hexdigest()[:16]


def run_design(cal, params, folder, trials, seed, jobs):
    """Every robot count x trials with the candidate's values, by zumotwin.evaluate (resumed:
    a killed evaluation keeps its finished runs); {robots: {"pucks_in_goal": [..], ...}}."""
    values = register.overrides(cal["entries"], params)
    try:
        return evaluate.evaluate(values, folder, trials=trials, seed=seed,
                                 counts=tuple(cal["counts"]), duration=cal["duration"],
                                 jobs=jobs, world=cal["world"], base_set=cal["set"])
    except subprocess.CalledProcessError as e:
        raise RuntimeError(f"zumotwin experiment exited {e.returncode}") from None


def scores(cal, result, counts=None):
    """Both objectives of a design's result against the hardware (on counts, default the fit's)."""
    counts = counts or cal["fit_counts"]
    twin = {r: result[r]["pucks_in_goal"] for r in counts}
    hw = {r: cal["hardware"]["counts"][r] for r in counts}
    pucks = cal["hardware"]["pucks"]
    return {name: obj.score(name, twin, hw, pucks) for name in obj.OBJECTIVES}


# ----------------------------------------------------------------------------------------------
# Locks: a candidate is evaluated by whoever holds its lock; a worker is alive while it holds its own


@contextlib.contextmanager
def flocked(path):
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing releases the lock; so does the process's death


def worker_alive(out, worker):
    """A worker holds DIR/workers/<id>.lock while it runs: a free lock means it died."""
    path = Path(out) / "workers" / f"{worker}.lock"
    if not path.exists():
        return False
    fd = os.open(path, os.O_RDWR)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)
    return False


def start_worker(out):
    """Take a lock that lives as long as this process; its id goes on every trial it runs."""
    worker = f"{socket.gethostname()}-{os.getpid()}-{time.time_ns() % 10**9}"
    path = Path(out) / "workers" / f"{worker}.lock"
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    fcntl.flock(fd, fcntl.LOCK_EX)
    return worker, fd


# ----------------------------------------------------------------------------------------------
# The study


def _optuna():
    import warnings

    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    # TPE's multivariate and constant_liar options are marked experimental in optuna 3.1.
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    return optuna


def storage_for(url, out, resume, path):
    """An optuna storage; a missing or corrupt database on --resume is bad input."""
    optuna = _optuna()
    if url is None:
        db = Path(out) / "study.db"
        if resume and not db.exists():
            raise InputError(str(db), "file", "no study database to resume (run without --resume)")
        if db.exists():
            with open(db, "rb") as f:
                if f.read(16) != b"SQLite format 3\x00":
                    raise InputError(str(db), "file", "not an SQLite study database")
        url = f"sqlite:///{db}"
        Path(out).mkdir(parents=True, exist_ok=True)
    if url.startswith("journal:"):
        file = url[len("journal:"):]
        if resume and not Path(file).exists():
            raise InputError(file, "file", "no study journal to resume")
        Path(file).parent.mkdir(parents=True, exist_ok=True)
        return optuna.storages.JournalStorage(optuna.storages.JournalFileStorage(file))
    kwargs = {"connect_args": {"timeout": 120}} if url.startswith("sqlite") else {}
    try:
        return optuna.storages.RDBStorage(url, engine_kwargs=kwargs)
    except Exception as e:  # sqlalchemy's many faults: one line naming the storage
        raise InputError(url, "storage", f"not an optuna study storage: {str(e).splitlines()[0]}")


def distributions(cal):
    optuna = _optuna()
    d = {}
    for u in cal["unknowns"]:
        if u["kind"] == "real":
            d[u["key"]] = optuna.distributions.FloatDistribution(*u["range"])
        elif u["kind"] == "int":
            d[u["key"]] = optuna.distributions.IntDistribution(*u["range"])
        else:
            d[u["key"]] = optuna.distributions.CategoricalDistribution(u["choices"])
    return d


def make_sampler(cal, salt):
    """TPE seeded per worker start (two workers must not draw the same start-up points); QMC's
    sequence lives in the study, so every worker shares one seed."""
    optuna = _optuna()
    s = cal["sampler"]
    if s["type"] == "qmc":
        return optuna.samplers.QMCSampler(qmc_type="sobol", scramble=True, seed=s["seed"],
                                          warn_independent_sampling=False)
    seed = int(hashlib.sha256(f"{s['seed']}/{salt}".encode()).hexdigest()[:8], 16)
    return optuna.samplers.TPESampler(seed=seed, n_startup_trials=s["startup"],
                                      multivariate=True, constant_liar=True,
                                      warn_independent_sampling=False)


def open_study(cal, out, storage, resume, salt):
    optuna = _optuna()
    names = [s.study_name for s in optuna.get_all_study_summaries(storage)]
    # resume None (--join): create or continue, whichever the storage needs.
    if resume and cal["name"] not in names:
        raise InputError(str(cal["file"]), "name", f"no study {cal['name']!r} in the storage to "
                         "resume")
    if resume is False and cal["name"] in names:
        raise InputError(str(out), "study", f"{cal['name']!r} exists: pass --resume to continue it")
    study = optuna.create_study(study_name=cal["name"], storage=storage, direction="minimize",
                                sampler=make_sampler(cal, salt), load_if_exists=True)
    have = study.user_attrs.get("cal_hash")
    if have is None:
        study.set_user_attr("cal_hash", cal["hash"])
    elif have != cal["hash"]:
        raise InputError(str(cal["file"]), "file", f"differs from the study's (hash {have}, this "
                         f"file {cal['hash']}): unknowns, design or data changed; use a new --out")
    return study


def recover_stale(study, out):
    """Trials left RUNNING by a dead worker, or failed by an interrupt, are failed and re-enqueued
    with their values: their candidate's lock and finished runs make the retry lose nothing."""
    optuna = _optuna()
    TS = optuna.trial.TrialState
    trials = study.get_trials(deepcopy=False)
    retried = {t.user_attrs.get("retry_of") for t in trials}
    for t in trials:
        stale = False
        if t.state == TS.RUNNING:
            w = t.user_attrs.get("worker")
            if w is None:  # asked, killed before it was tagged: old enough to be dead
                age = datetime.datetime.now() - t.datetime_start
                stale = age.total_seconds() > 300
            else:
                stale = not worker_alive(out, w)
            if stale:
                try:
                    study._storage.set_trial_state_values(t._trial_id, TS.FAIL)
                except Exception:  # another worker failed it first: it re-enqueues
                    continue
        elif t.state == TS.FAIL and t.user_attrs.get("interrupted"):
            stale = True
        if stale and t.number not in retried and t.params:
            study.enqueue_trial(t.params, user_attrs={"retry_of": t.number})
            retried.add(t.number)


def completed(study):
    optuna = _optuna()
    return study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))


def evaluations(study):
    """The trials that ran their candidate (not those that reused another's result)."""
    return [t for t in completed(study) if t.user_attrs.get("evaluated")]


def _runs_wall(folder, fallback):
    """Run wall time summed over the evaluation's runs (s): what it cost, across resumes."""
    try:
        with open(Path(folder) / "out" / "runs.csv") as f:
            return sum(float(r["run_wall_time_s"]) for r in csv.DictReader(f))
    except (OSError, KeyError, ValueError):
        return fallback


def _eval_wall(out, t):
    return _runs_wall(Path(out) / "evals" / t.user_attrs["candidate"], t.user_attrs["wall_s"])


def _result_file(out, h):
    return Path(out) / "evals" / h / "result.json"


def evaluate_trial(study, trial, cal, out, jobs, worker):
    """Evaluate the trial's candidate unless some trial has; tell optuna the objective."""
    params = trial.params
    h = candidate_hash(params)
    trial.set_user_attr("candidate", h)
    trial.set_user_attr("worker", worker)
    folder = Path(out) / "evals" / h
    # Everything under the candidate's lock, the tell included: whoever takes it next sees
    # whether a trial already holds this candidate's result.
    with flocked(folder / "lock"):
        owned = any(t.user_attrs.get("candidate") == h and t.user_attrs.get("evaluated")
                    for t in completed(study))
        rf = _result_file(out, h)
        if rf.exists():  # evaluated before (or by a worker killed before its tell)
            result = json.loads(rf.read_text())
        else:
            with open(folder / "starts", "a") as f:
                f.write(f"{trial.number} {worker}\n")
            t0 = time.time()
            try:
                design = run_design(cal, params, folder, cal["trials"], cal["seed"], jobs)
            except RuntimeError as e:
                trial.set_user_attr("error", str(e))
                study.tell(trial, state=_optuna().trial.TrialState.FAIL)
                print(f"zumotwin: calibrate: trial {trial.number}: {e}", file=sys.stderr)
                return None
            result = {"params": params, "design": {str(r): v for r, v in design.items()},
                      "wall_s": _runs_wall(folder, time.time() - t0)}
            write_atomic(rf, json.dumps(result, indent=1))
        design = {int(r): v for r, v in result["design"].items()}
        s = scores(cal, design)
        trial.set_user_attr("evaluated", not owned)
        trial.set_user_attr("wall_s", 0.0 if owned else result["wall_s"])
        trial.set_user_attr("mean_z2", s["mean_z2"])
        trial.set_user_attr("nll", s["nll"])
        for r in cal["counts"]:
            trial.set_user_attr(f"pucks_{r}", design[r]["pucks_in_goal"])
            trial.set_user_attr(f"stuck_{r}", design[r]["stuck_events"])
        value = s[cal["objective"]]
        study.tell(trial, value if math.isfinite(value) else 1e300)
    return value


def search(study, cal, out, jobs, worker):
    """Ask, evaluate, tell until the budget of distinct evaluated candidates is spent."""
    optuna = _optuna()
    dists = distributions(cal)
    asked = 0
    while True:
        recover_stale(study, out)
        running = [t for t in study.get_trials(deepcopy=False,
                                               states=(optuna.trial.TrialState.RUNNING,))]
        done = {t.user_attrs["candidate"] for t in evaluations(study)}
        if len(done) + len(running) >= cal["budget"]:
            return
        if len(study.trials) >= TRIALS_PER_BUDGET * cal["budget"]:
            print(f"zumotwin: calibrate: the sampler proposed only evaluated candidates in "
                  f"{len(study.trials)} trials; {len(done)} of budget {cal['budget']} evaluated "
                  "(the space is smaller than the budget)", file=sys.stderr)
            return
        trial = study.ask(dists)
        asked += 1
        try:
            v = evaluate_trial(study, trial, cal, out, jobs, worker)
        except KeyboardInterrupt:
            trial.set_user_attr("interrupted", True)
            study.tell(trial, state=optuna.trial.TrialState.FAIL)
            raise
        if v is not None:
            n = len(evaluations(study))
            print(f"zumotwin: calibrate: trial {trial.number} {cal['objective']} {v:.3f} "
                  f"({n}/{cal['budget']} evaluated)", file=sys.stderr)
        write_evaluations(study, cal, out)


# ----------------------------------------------------------------------------------------------
# Confirmation on fresh seeds: the winner's curse and the twin's trial noise


def confirm(study, cal, out, jobs):
    """Re-evaluate the best candidates on fresh seeds; [{params, search, fresh scores, design}]."""
    k = cal["confirm"]["candidates"]
    best = sorted(evaluations(study), key=lambda t: t.value)[:k]
    rows = []
    for t in best:
        h = t.user_attrs["candidate"]
        c = cal["confirm"]
        folder = Path(out) / "confirm" / f"{h}-n{c['trials']}-s{c['seed']}"
        rf = folder / "result.json"
        with flocked(folder / "lock"):
            if rf.exists():
                design = {int(r): v for r, v in json.loads(rf.read_text())["design"].items()}
            else:
                design = run_design(cal, t.params, folder, cal["confirm"]["trials"],
                                    cal["confirm"]["seed"], jobs)
                write_atomic(rf, json.dumps({"params": t.params,
                                             "design": {str(r): v for r, v in design.items()}},
                                            indent=1))
        rows.append({"trial": t.number, "candidate": h, "params": t.params,
                     "search": {"nll": t.user_attrs["nll"], "mean_z2": t.user_attrs["mean_z2"]},
                     "fresh": scores(cal, design), "design": design,
                     "search_design": {r: t.user_attrs[f"pucks_{r}"] for r in cal["counts"]}})
    return rows


def noise_table(cal, rows):
    """Per candidate and robot count: the twin's per-trial SD on fresh seeds, and the objective's
    change from the search seeds to fresh ones (what a re-evaluation moves it by)."""
    out = []
    for row in rows:
        for r in cal["counts"]:
            xs = row["design"][r]["pucks_in_goal"]
            m, v = obj.mean_and_var(xs)
            sm, _ = obj.mean_and_var(row["search_design"][r])
            out.append({"candidate": row["candidate"], "robots": r, "n": len(xs), "mean": m,
                        "sd": math.sqrt(v), "search_mean": sm})
    return out


# ----------------------------------------------------------------------------------------------
# Outputs


def write_evaluations(study, cal, out):
    """evaluations.csv: one row per evaluated candidate, in trial order."""
    keys = [u["key"] for u in cal["unknowns"]]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["trial", "candidate", *keys, "objective", "nll", "mean_z2", "runs_wall_s",
                *[f"mean_{r}" for r in cal["counts"]], *[f"pucks_{r}" for r in cal["counts"]],
                *[f"stuck_mean_{r}" for r in cal["counts"]]])
    for t in sorted(evaluations(study), key=lambda t: t.number):
        a = t.user_attrs
        w.writerow([t.number, a["candidate"], *[t.params[k] for k in keys], repr(t.value),
                    repr(a["nll"]), repr(a["mean_z2"]), f"{_eval_wall(out, t):.1f}",
                    *[f"{obj.mean_and_var(a[f'pucks_{r}'])[0]:.2f}" for r in cal["counts"]],
                    *[" ".join(map(str, a[f"pucks_{r}"])) for r in cal["counts"]],
                    *[f"{obj.mean_and_var(a[f'stuck_{r}'])[0]:.1f}" for r in cal["counts"]]])
    write_atomic(Path(out) / "evaluations.csv", buf.getvalue())


def write_profile(cal, out, winner, n_evals):
    lines = [
        f"# Calibrated profile from `zumotwin calibrate {cal['file'].name}` (docs/calibration.md).",
        f"# Fitted: {', '.join(u['key'] for u in cal['unknowns'])} to {cal['hardware_file'].name}"
        f" robot counts {cal['fit_counts']},",
        f"# objective {cal['objective']}, {n_evals} evaluations of {cal['trials']} trials per "
        f"count x {cal['duration']:g} s (seed {cal['seed']}),",
        f"# winner of {len(winner['all'])} re-evaluated on {cal['confirm']['trials']} fresh "
        f"trials per count (seed {cal['confirm']['seed']}): {cal['objective']} "
        f"{winner['fresh'][cal['objective']]:.3f}." if winner["all"] else
        f"# the best on the search seeds, not re-evaluated (confirm.candidates 0): "
        f"{cal['objective']} {winner['fresh'][cal['objective']]:.3f}.",
        f"# Base: {cal['profile'].name} (its other keys below)." if cal.get("profile") else
        "# Every other key keeps the world's value.",
    ]
    values = dict(cal["profile_values"]) | winner["params"]
    body = yaml.safe_dump(values, sort_keys=True, default_flow_style=False)
    write_atomic(Path(out) / "best_profile.yaml", "\n".join(lines) + "\n" + body)


def write_importance(study, cal, out):
    """importance.csv by fANOVA over the completed evaluations (optuna.importance)."""
    optuna = _optuna()
    ev = evaluations(study)
    path = Path(out) / "importance.csv"
    if len(cal["unknowns"]) < 2 or len(ev) < 3:
        why = "one unknown" if len(cal["unknowns"]) < 2 else f"{len(ev)} evaluations (< 3)"
        write_atomic(path, "key,importance\n" + "".join(
            f"{u['key']},not computed: {why}\n" for u in cal["unknowns"]))
        return None
    try:
        imp = optuna.importance.get_param_importances(
            study, evaluator=optuna.importance.FanovaImportanceEvaluator(seed=0),
            params=[u["key"] for u in cal["unknowns"]],
            target=lambda t: t.value)
    except (RuntimeError, ValueError) as e:
        print(f"zumotwin: calibrate: importance not computed: {e}", file=sys.stderr)
        return None
    write_atomic(path, "key,importance\n" + "".join(f"{k},{v:.4f}\n" for k, v in imp.items()))
    return imp


def write_plot(study, cal, out):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker
    except ImportError:
        print("zumotwin: calibrate: no matplotlib: convergence.png not drawn", file=sys.stderr)
        return
    ev = sorted(evaluations(study), key=lambda t: t.number)
    if not ev:
        return
    xs = list(range(1, len(ev) + 1))
    ys = [t.value for t in ev]
    best = [min(ys[: i + 1]) for i in range(len(ys))]
    fig, (a, b) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    a.plot(xs, ys, "o", color="0.5", label="evaluation")
    a.step(xs, best, where="post", color="C3", label="best so far")
    a.set_ylabel(cal["objective"])
    a.set_title(f"{cal['name']}: {len(ev)} evaluations, {cal['trials']} trials per count")
    a.legend()
    hw = cal["hardware"]["counts"]
    for i, r in enumerate(cal["counts"]):
        means = [obj.mean_and_var(t.user_attrs[f"pucks_{r}"])[0] for t in ev]
        b.plot(xs, means, ".-", color=f"C{i}", lw=0.6, label=f"{r} robot(s)")
        b.axhline(obj.mean_and_var(hw[r])[0], color=f"C{i}", ls="--", lw=1)
    b.set_xlabel("evaluation")
    b.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    b.set_ylabel("twin mean pucks in goal (dashed: hardware)")
    b.legend(fontsize=8)
    fig.tight_layout()
    tmp = Path(out) / "convergence.png.tmp"
    fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
    os.replace(tmp, Path(out) / "convergence.png")


def _set_arg(key, value):
    text = ("true" if value else "false") if isinstance(value, bool) else str(value)
    return f"{key}={text}"


def orbit_check(cal, params):
    """The orbit's sense as docs/oc2-diagnosis.md §6-7 measure it: `zumotwin kinematic` (the
    world's controller on an ideal unicycle over its field) from its default starts, 80 s, with a
    3 and a 6 mm sensor footprint; {footprint: [clockwise m/s per start]}. The paper: "the robots
    will be guided in a clockwise pattern around the structure"."""
    values = {**cal["set"], **register.overrides(cal["entries"], params)}
    sets = [a for k, v in sorted(values.items()) for a in ("--set", _set_arg(k, v))]
    out = {}
    for fp in (0.003, 0.006):
        done = subprocess.run([_zumotwin(), "kinematic", str(cal["world"]), "--geometry", "robot",
                               "--footprint", str(fp), "--duration", "80", *sets],
                              capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"zumotwin kinematic: {done.stderr.strip()}")
        # rows: "[x, y, yaw]  [x, y, yaw]  cw on_black near_goal"
        out[fp] = [float(line.split("]")[2].split()[0]) for line in done.stdout.splitlines()[2:]
                   if line.startswith("[")]
    return out


def orbits_clockwise(res):
    """The verdict rule: every start, with every footprint, orbits clockwise."""
    return all(v > 0 for vs in res.values() for v in vs)


def _zumotwin():
    return os.environ.get("ZUMOTWIN_BIN") or str(REPO / "build" / "zumotwin")


def _interval(xs):
    m, lo, hi = obj.t_interval(xs)
    return m, lo, hi


def _held_out_line(r, winner, hw):
    """Leave one count out: the prediction on fresh seeds against the hardware, rule 4 pucks."""
    predicted = obj.mean_and_var(winner["design"][r]["pucks_in_goal"])[0]
    measured = obj.mean_and_var(hw[r])[0]
    verdict = "holds" if abs(predicted - measured) <= 4 else "does not hold"
    return (f"{r} robots predicted {predicted:.1f} against the hardware's {measured:.1f} "
            f"(rule: within 4 pucks: {verdict})")


def write_report(study, cal, out, rows, winner, imp, wall_s):
    """report.md: the search, the confirmation, Table I on fresh seeds, the held-out counts.
    winner: the best confirmed candidate, or the best on the search seeds when none was."""
    ev = evaluations(study)
    keys = [u["key"] for u in cal["unknowns"]]
    hw = cal["hardware"]["counts"]
    L = [f"# Calibration {cal['name']}", ""]
    L.append(f"{len(ev)} evaluations ({cal['trials']} trials per robot count x "
             f"{len(cal['counts'])} counts x {cal['duration']:g} s, seed {cal['seed']}, "
             f"common random numbers), objective `{cal['objective']}` on counts "
             f"{cal['fit_counts']}; sampler {cal['sampler']['type']}; "
             f"run time of the evaluations (summed over their runs, resumes included) "
             f"{sum(_eval_wall(out, t) for t in ev) / 60:.1f} min.")
    L += ["", "| unknown | unit | range | fitted |", "|---|---|---|---|"]
    for u in cal["unknowns"]:
        dom = u.get("range", u.get("choices"))
        L.append(f"| {u['key']} | {u['unit']} | {dom} | "
                 f"{winner['params'][u['key']] if winner else ''} |")
    if imp:
        L += ["", "fANOVA importance over the evaluations (biased towards where the sampler "
              "went): " + ", ".join(f"{k} {v:.2f}" for k, v in imp.items())]
    if rows:
        L += ["", f"## Confirmation: the best {len(rows)} re-evaluated on "
              f"{cal['confirm']['trials']} fresh trials per count (seed {cal['confirm']['seed']})",
              "", f"| trial | {' | '.join(keys)} | {cal['objective']} search | fresh | mean_z2 "
              "fresh |", "|---" * (len(keys) + 4) + "|"]
        for r in rows:
            L.append(f"| {r['trial']} | " + " | ".join(f"{r['params'][k]:.4g}"
                     if isinstance(r['params'][k], float) else str(r['params'][k]) for k in keys)
                     + f" | {r['search'][cal['objective']]:.2f} | "
                     f"{r['fresh'][cal['objective']]:.2f} | {r['fresh']['mean_z2']:.2f} |")
        L += ["", "Winner (best on the fresh seeds): trial "
              f"{winner['trial']}. Table I on its fresh seeds (95 % Student-t interval):", "",
              "| robots | hardware | hardware mean | twin mean | 95 % interval | twin SD | n | "
              "hardware mean inside | fitted on |", "|---|---|---|---|---|---|---|---|---|"]
        for r in cal["counts"]:
            xs = winner["design"][r]["pucks_in_goal"]
            m, lo, hi = _interval(xs)
            lo, hi = max(lo, 0.0), min(hi, float(cal["hardware"]["pucks"]))  # counts are bounded
            hm = obj.mean_and_var(hw[r])[0]
            inside = lo is not None and lo <= hm <= hi
            L.append(f"| {r} | {' '.join(map(str, hw[r]))} | {hm:.1f} | {m:.1f} | "
                     f"{lo:.1f}-{hi:.1f} | {math.sqrt(obj.mean_and_var(xs)[1]):.1f} | {len(xs)} | "
                     f"{'yes' if inside else 'no'} | "
                     f"{'yes' if r in cal['fit_counts'] else 'no (held out)'} |")
        held = [r for r in cal["counts"] if r not in cal["fit_counts"]]
        if held:
            L += ["", "Held out: " + "; ".join(_held_out_line(r, winner, hw) for r in held)]
        L += ["", "## The twin's trial noise (fresh seeds)", "",
              "| candidate | robots | n | mean fresh | mean on search seeds | per-trial SD |",
              "|---|---|---|---|---|---|"]
        for n in noise_table(cal, rows):
            L.append(f"| {n['candidate']} | {n['robots']} | {n['n']} | {n['mean']:.1f} | "
                     f"{n['search_mean']:.1f} | {n['sd']:.1f} |")
    if cal["orbit_check"] and winner:
        L += ["", "## Orbit sense (docs/oc2-diagnosis.md §6-7: kinematic model, default starts, "
              "80 s)", "", "Rule: the paper's clockwise orbit holds when every start orbits "
              "clockwise (speed > 0) with both footprints.", "",
              "| profile | footprint | clockwise m/s per start | verdict |", "|---|---|---|---|"]
        for name, params in (("world defaults", {}), ("fitted", winner["params"])):
            try:
                res = orbit_check(cal, params)
            except RuntimeError as e:
                L.append(f"| {name} | | {e} | not measured |")
                continue
            for fp, vs in res.items():
                every = all(v > 0 for v in vs)
                L.append(f"| {name} | {fp * 1000:.0f} mm | {' '.join(f'{v:+.3f}' for v in vs)} | "
                         f"{'every start clockwise' if every else 'not every start'} |")
            verdict = "holds" if orbits_clockwise(res) else "contradicts the paper"
            L.append(f"| {name} | both | | **{verdict}** |")
    write_atomic(Path(out) / "report.md", "\n".join(L) + "\n")


def finish(study, cal, out, jobs, wall_s):
    write_evaluations(study, cal, out)
    rows = confirm(study, cal, out, jobs) if cal["confirm"]["candidates"] else []
    rows.sort(key=lambda r: r["fresh"][cal["objective"]])
    imp = write_importance(study, cal, out)
    write_plot(study, cal, out)
    ev = evaluations(study)
    if rows:
        winner = dict(rows[0], all=rows)
    elif ev:
        t = min(ev, key=lambda t: t.value)
        winner = {"params": t.params, "all": [], "fresh": {cal["objective"]: t.value}}
    else:
        winner = None
    if winner:
        write_profile(cal, out, winner, len(ev))
    # Best first, so the first candidate is the winner (scripts/pseudo-verdict.py reads it so).
    write_atomic(Path(out) / "confirm.json", json.dumps(
        [{k: v for k, v in r.items() if k != "design"} | {
            "design": {str(c): d for c, d in r["design"].items()}} for r in rows],
        indent=1, default=str))
    write_report(study, cal, out, rows, winner, imp, wall_s)


# ----------------------------------------------------------------------------------------------


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="zumotwin calibrate",
                                 description="Fit the register's unknowns to the hardware's trials")
    ap.add_argument("cal", help="calibration file (worlds/calibration/*.yaml, docs/calibration.md)")
    ap.add_argument("--out", required=True, help="output folder (the study, evaluations, results)")
    ap.add_argument("-j", "--jobs", type=int, default=0,
                    help="runs of one evaluation in parallel (default: all cores)")
    ap.add_argument("--resume", action="store_true",
                    help="continue or join the study in --out / --storage")
    ap.add_argument("--join", action="store_true",
                    help="start the study or join it if it exists with this file (job arrays)")
    ap.add_argument("--hold-out", type=int, metavar="R",
                    help="fit on every robot count but R and predict R (leave one count out; "
                    "the study is named NAME-without-R)")
    ap.add_argument("--storage", help="optuna storage URL (default sqlite:///OUT/study.db), or "
                    "journal:FILE for a journal file on shared storage")
    return ap.parse_args(argv)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    if a.jobs < 0:
        raise InputError("command line", "--jobs", "a number of processes >= 1 (0 = all cores)")
    cal = load_cal(a.cal)
    if a.hold_out is not None:
        hold_out(cal, a.hold_out)
    out = Path(a.out)
    if a.join and a.resume:
        raise InputError("command line", "--join", "either --join or --resume")
    if not a.resume and not a.join and out.exists() and any(out.iterdir()):
        raise InputError(str(out), "--out", "holds results: pass --resume to continue them, or "
                         "choose an empty folder")
    if a.resume and not out.is_dir():
        raise InputError(str(out), "--out", "no calibration folder to resume")
    storage = storage_for(a.storage, out, a.resume, a.cal)
    out.mkdir(parents=True, exist_ok=True)
    worker, _lock = start_worker(out)
    t0 = time.time()
    # The sampler's seed depends on the study's history, and on the worker only when others run
    # beside it: a lone calibration is reproducible, parallel ones do not draw the same points.
    salt = str(len(_trials_safe(storage, cal)))
    if any(worker_alive(out, p.stem) for p in (out / "workers").glob("*.lock") if p.stem != worker):
        salt += f"/{worker}"
    study = open_study(cal, out, storage, None if a.join else a.resume, salt=salt)
    if cal["start"] and not study.trials:
        study.enqueue_trial(cal["start"], user_attrs={"start": True})
    search(study, cal, out, a.jobs, worker)
    with flocked(out / "finish.lock"):
        finish(study, cal, out, a.jobs, time.time() - t0)
    print(f"zumotwin: calibrate: {len(evaluations(study))} evaluations -> {out}", file=sys.stderr)
    return 0


def _trials_safe(storage, cal):
    optuna = _optuna()
    try:
        return optuna.load_study(study_name=cal["name"], storage=storage).trials
    except KeyError:
        return []


if __name__ == "__main__":
    main_guard(main)

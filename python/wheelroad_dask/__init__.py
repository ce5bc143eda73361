"""wheelroad_dask: a `wheelroad sweep` SPEC run on a Dask cluster (docs/sweep.md, "On a Dask cluster").

The same SPEC (JSON), the same cases in the same order, the same statistics and
the same CSV table (columns, number formatting) as `wheelroad sweep`; the runs
go to the workers of a `dask.distributed.Client` (a scheduler address, or a
LocalCluster) and run there with fmpy (whose `simulate_fmu` semantics the
bundled master follows).

The FMU is the unit shipped to the workers: its bytes are scattered to every
worker once (`client.scatter(..., broadcast=True)`), each worker process
unpacks them once (cached by SHA-256) and instantiates the FMU afresh for
every run. No shared file system is needed.

Only FMU SPECs: the study SPECs (`"study": "pavement-load" | "obstacle" |
"braking"`) run the Rust library and are `wheelroad sweep`-only; they are
refused with a message saying so.

With `histories` (a folder), each run's time history is written there as
`wheelroad sweep --histories` writes it: `run-<N>.csv` (N zero-padded to the
width of the last run number), `time` and the SPEC's outputs at every sample.

A failed run (an exception in fmpy: a refused parameter, fmi2Error) is a row
with its error. A worker that dies mid-run loses no run: the scheduler
reschedules its tasks on the other workers (`distributed.scheduler.allowed-failures`,
3 by default); a run whose workers died more often than that is an error row.
"""

import atexit
import csv
import hashlib
import io
import json
import math
import os
import shutil
import tempfile
import zipfile

from . import stats as _stats

__all__ = ["SpecError", "Spec", "read_spec", "parse_spec", "fmt_float", "sweep", "table_csv", "run_case",
           "history_file", "prepare_histories"]

KEYS = ("fmu", "study", "start", "stop", "step", "from", "parameters", "grid", "cases", "seeds", "outputs", "statistics")
STUDIES = ("pavement-load", "obstacle", "braking")
MAX_RUNS = 1_000_000


class SpecError(ValueError):
    """A SPEC that cannot run; the message names the JSON path."""


def fmt_float(x):
    """Rust's `{:?}` of an f64: the shortest round-trip digits, decimal for
    1e-4 <= |x| < 1e16 (always with a fraction, `1.0`), else `1.5e-7`, `1e16`;
    `NaN`, `inf`, `-inf`, `-0.0`."""
    if x != x:
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if x == 0.0:
        return "-0.0" if math.copysign(1.0, x) < 0 else "0.0"
    sign = "-" if x < 0 else ""
    a = abs(x)
    mant, _, e = repr(a).partition("e")
    exp = int(e) if e else 0
    ip, _, fp = mant.partition(".")
    digits = (ip + fp).lstrip("0")
    # value = 0.<digits> * 10^point  with point = position of the decimal point in digits
    point = len(ip.lstrip("0")) + exp if ip.lstrip("0") else exp - (len(fp) - len(fp.lstrip("0")))
    digits = digits.rstrip("0") or "0"
    n = len(digits)
    if 1e-4 <= a < 1e16:
        if point >= n:
            return sign + digits + "0" * (point - n) + ".0"
        if point > 0:
            return sign + digits[:point] + "." + digits[point:]
        return sign + "0." + "0" * (-point) + digits
    sci = point - 1
    return sign + digits[0] + ("." + digits[1:] if n > 1 else "") + "e" + str(sci)


def fmt_param(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return fmt_float(v)
    return str(v)


def csv_field(s):
    if any(c in s for c in ',"\n\r'):
        return '"' + s.replace('"', '""') + '"'
    return s


def _kind(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, (int, float)):
        return "a number"
    if isinstance(v, str):
        return "a string"
    if isinstance(v, list):
        return "an array"
    return "an object"


def _q(k):
    return "[" + json.dumps(k) + "]"


def _pairs(pairs):
    """object_pairs_hook: keeps order and duplicates."""
    return _Obj(pairs)


class _Obj(list):
    pass


def _object(v, path):
    if not isinstance(v, _Obj):
        raise SpecError(f"{path}: expected an object, found {_kind(v)}")
    seen = set()
    for k, _ in v:
        if k in seen:
            raise SpecError(f"{path}{_q(k)}: the key appears twice")
        if k == "":
            raise SpecError(f"{path}: an empty key")
        seen.add(k)
    return list(v)


def _array(v, path):
    if not isinstance(v, list) or isinstance(v, _Obj):
        raise SpecError(f"{path}: expected an array, found {_kind(v)}")
    return v


def _param(v, path):
    if isinstance(v, (bool, int, float, str)):
        return v
    raise SpecError(f"{path}: a parameter value must be a number, a string or a boolean, not {_kind(v)}")


def _number(v, path, unit):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise SpecError(f"{path}: expected a number [{unit}], found {_kind(v)}")
    x = float(v)
    if not math.isfinite(x):
        raise SpecError(f"{path}: {x} {unit} is not a finite number")
    return x


class Spec:
    """A checked SPEC (see `parse_spec`)."""

    def __init__(self):
        self.fmu = None
        self.start = self.stop = self.step = self.from_ = None
        self.parameters = []  # (name, value)
        self.cases = [[]]  # list of [(name, value)]
        self.grid = []  # (name, [values])
        self.seeds = None  # (name, first, count)
        self.outputs = []
        self.statistics = []  # names
        self.columns = []  # (name, path)

    def run_count(self):
        n = len(self.cases)
        for _, v in self.grid:
            n *= len(v)
        return n * (self.seeds[2] if self.seeds else 1)

    def stat_columns(self):
        return [f"{o}.{s}" for o in self.outputs for s in self.statistics]

    def header(self):
        return ["run"] + [c for c, _ in self.columns] + self.stat_columns() + ["error"]

    def expand(self):
        """The runs as (index, [value or None per column]) in table order:
        cases, then the grid (the last list fastest), then the seeds."""
        col = {c: i for i, (c, _) in enumerate(self.columns)}
        grid_n = 1
        for _, v in self.grid:
            grid_n *= len(v)
        nseeds = self.seeds[2] if self.seeds else 1
        out = []
        for case in self.cases:
            for g in range(grid_n):
                for s in range(nseeds):
                    vals = [None] * len(self.columns)
                    for k, v in case:
                        vals[col[k]] = v
                    rest = g
                    for k, lst in reversed(self.grid):
                        vals[col[k]] = lst[rest % len(lst)]
                        rest //= len(lst)
                    if self.seeds:
                        vals[col[self.seeds[0]]] = self.seeds[1] + s
                    out.append((len(out), vals))
        return out

    def assignments(self, values):
        a = list(self.parameters)
        a += [(c, v) for (c, _), v in zip(self.columns, values) if v is not None]
        return a


def read_spec(path):
    """Reads and checks a SPEC file; a relative "fmu" is relative to the file's folder."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    try:
        return parse_spec(text, os.path.dirname(os.path.abspath(path)))
    except SpecError as e:
        raise SpecError(f"{path}: {e}") from None


def parse_spec(text, base="."):
    """The checks of `wheelroad sweep` (same paths in the messages)."""
    try:
        doc = json.loads(text, object_pairs_hook=_pairs)
    except json.JSONDecodeError as e:
        raise SpecError(f"not valid JSON: {e}") from None
    top = _object(doc, "$")
    get = dict(top).get
    for k, _ in top:
        if k not in KEYS:
            raise SpecError(f"$.{k}: unknown key (the keys are {', '.join(KEYS)})")
    s = Spec()
    if get("study") is not None:
        raise SpecError(
            f"$.study: the study SPECs ({', '.join(STUDIES)}) run the Rust library and are `wheelroad sweep`-only; "
            "wheelroad_dask runs FMU SPECs (\"fmu\": a .fmu file)"
        )
    fmu = get("fmu")
    if fmu is None:
        raise SpecError('$: give "fmu" (an .fmu file)')
    if not isinstance(fmu, str) or not fmu:
        raise SpecError(f"$.fmu: expected a path (a string), found {_kind(fmu)}")
    s.fmu = os.path.join(base, fmu)
    for k in ("start", "stop", "step", "from"):
        if get(k) is not None:
            setattr(s, "from_" if k == "from" else k, _number(get(k), f"$.{k}", "s"))
    if s.start is not None and s.stop is not None and s.stop < s.start:
        raise SpecError(f"$.stop: {s.stop} s is before $.start = {s.start} s")
    if s.step is not None and s.step <= 0:
        raise SpecError(f"$.step: {s.step} s must be positive")
    paths = {}
    if get("parameters") is not None:
        for k, v in _object(get("parameters"), "$.parameters"):
            p = f"$.parameters{_q(k)}"
            s.parameters.append((k, _param(v, p)))
            paths[k] = p
    if get("cases") is not None:
        lst = _array(get("cases"), "$.cases")
        if not lst:
            raise SpecError("$.cases: an empty list (leave the key out for one case)")
        s.cases = []
        for i, case in enumerate(lst):
            cp = f"$.cases[{i}]"
            vals = []
            for k, v in _object(case, cp):
                p = f"{cp}{_q(k)}"
                if k in dict(s.parameters):
                    raise SpecError(f"{p}: also given in {paths[k]}")
                vals.append((k, _param(v, p)))
                if k not in [c for c, _ in s.columns]:
                    s.columns.append((k, p))
            s.cases.append(vals)
    colpath = lambda k: next((p for c, p in s.columns if c == k), None) or paths.get(k)  # noqa: E731
    if get("grid") is not None:
        obj = _object(get("grid"), "$.grid")
        if not obj:
            raise SpecError("$.grid: an empty grid (leave the key out, or give each parameter a list)")
        for k, v in obj:
            p = f"$.grid{_q(k)}"
            if colpath(k):
                raise SpecError(f"{p}: also given in {colpath(k)}")
            lst = _array(v, p)
            if not lst:
                raise SpecError(f"{p}: an empty list of values (the grid would have no case)")
            s.grid.append((k, [_param(x, f"{p}[{i}]") for i, x in enumerate(lst)]))
            s.columns.append((k, p))
    if get("seeds") is not None:
        obj = _object(get("seeds"), "$.seeds")
        for k, _ in obj:
            if k not in ("name", "first", "count"):
                raise SpecError(f"$.seeds.{k}: unknown key (the keys are name, first, count)")
        d = dict(obj)
        name = d.get("name")
        if name is None:
            raise SpecError('$.seeds: give "name" (the seed parameter), "first" and "count"')
        if not isinstance(name, str) or not name:
            raise SpecError(f"$.seeds.name: expected a parameter name, found {_kind(name)}")
        for k in ("first", "count"):
            if k not in d:
                raise SpecError(f"$.seeds.{k}: missing")
            if isinstance(d[k], bool) or not isinstance(d[k], int):
                raise SpecError(f"$.seeds.{k}: expected an integer, found {_kind(d[k])}")
        if d["count"] < 1:
            raise SpecError(f"$.seeds.count: {d['count']} must be at least 1")
        if colpath(name):
            raise SpecError(f"$.seeds.name: {json.dumps(name)} is also given in {colpath(name)}")
        s.columns.append((name, "$.seeds.name"))
        s.seeds = (name, d["first"], min(d["count"], MAX_RUNS + 1))
    outs = get("outputs")
    if outs is None:
        raise SpecError("$.outputs: missing (the variables to record and reduce to statistics)")
    outs = _array(outs, "$.outputs")
    if not outs:
        raise SpecError("$.outputs: an empty list")
    for i, o in enumerate(outs):
        if not isinstance(o, str) or not o:
            raise SpecError(f"$.outputs[{i}]: expected a variable name, found {_kind(o)}")
        if o in s.outputs:
            raise SpecError(f"$.outputs[{i}]: {json.dumps(o)} appears twice")
        s.outputs.append(o)
    st = get("statistics")
    if st is None:
        s.statistics = list(_stats.NAMES)
    else:
        st = _array(st, "$.statistics")
        if not st:
            raise SpecError("$.statistics: an empty list")
        for i, n in enumerate(st):
            if not isinstance(n, str):
                raise SpecError(f"$.statistics[{i}]: expected a statistic's name, found {_kind(n)}")
            try:
                _stats.parse(n)
            except ValueError as e:
                raise SpecError(f"$.statistics[{i}]: {e}") from None
            if n in s.statistics:
                raise SpecError(f"$.statistics[{i}]: {json.dumps(n)} appears twice")
            s.statistics.append(n)
    if s.run_count() > MAX_RUNS:
        raise SpecError(f"$: the SPEC expands to {s.run_count()} runs, more than {MAX_RUNS}")
    return s


def check_fmu(spec, md):
    """The names of the SPEC against the FMU's model description (fmpy's)."""
    params = {v.name for v in md.modelVariables if v.variability != "constant"}
    outputs = {v.name for v in md.modelVariables if v.type != "String"}
    for name, value in spec.parameters:
        if name not in params:
            raise SpecError(f"$.parameters{_q(name)}: the FMU {md.modelName} has no parameter {json.dumps(name)}")
    for name, path in spec.columns:
        if name not in params:
            raise SpecError(f"{path}: the FMU {md.modelName} has no parameter {json.dumps(name)}")
    for i, o in enumerate(spec.outputs):
        if o not in outputs:
            raise SpecError(f"$.outputs[{i}]: the FMU {md.modelName} has no variable {json.dumps(o)}")


# ---------------------------------------------------------------- the worker side

_UNPACKED = {}


def _scratch_dir(prefix):
    """A new folder for an unpacked FMU: inside the Dask worker's own local directory, which
    the worker removes when it closes (and the next worker on that host removes if this one
    was killed); outside a worker, a temporary folder removed when the process exits."""
    try:
        from distributed import get_worker

        base = get_worker().local_directory
    except (ImportError, ValueError):  # not in a Dask worker
        base = None
    d = tempfile.mkdtemp(prefix=prefix, dir=base)
    if base is None:
        atexit.register(shutil.rmtree, d, ignore_errors=True)
    return d


def _unpacked(fmu_bytes):
    """The FMU unpacked once per worker process (by SHA-256), with its model description."""
    key = hashlib.sha256(fmu_bytes).hexdigest()
    hit = _UNPACKED.get(key)
    if hit is None:
        from fmpy import read_model_description

        d = _scratch_dir(f"wheelroad-dask-{key[:12]}-")
        with zipfile.ZipFile(io.BytesIO(fmu_bytes)) as z:
            z.extractall(d)
        hit = (d, read_model_description(d, validate=False))
        _UNPACKED[key] = hit
    return hit


def _start_values(md, assignments):
    """SPEC values as fmpy start values: Enumeration item names as their numbers."""
    types = {v.name: v for v in md.modelVariables}
    out = {}
    for name, value in assignments:
        v = types.get(name)
        if v is not None and v.type == "Enumeration" and isinstance(value, str):
            items = {it.name: int(it.value) for it in v.declaredType.items} if v.declaredType else {}
            if value.strip() in items:
                value = items[value.strip()]
        out[name] = value
    return out


def run_case(fmu_bytes, spec_fields, index, values, history=False):
    """One run on a worker: (index, [statistics] or None, error or "", history), the history
    (with `history`) the rows [time, outputs...] of every sample and which outputs are written
    as integers (Integer, Enumeration and Boolean variables), else None."""
    try:
        from fmpy import simulate_fmu

        start, stop, step, from_, outputs, statistics, assignments = spec_fields
        d, md = _unpacked(fmu_bytes)
        r = simulate_fmu(
            d,
            validate=False,
            start_time=start,
            stop_time=stop,
            output_interval=step,
            start_values=_start_values(md, assignments),
            output=list(outputs),
            fmi_type="CoSimulation",
            model_description=md,
        )
        time = [float(t) for t in r["time"]]
        lo = from_ if from_ is not None else -math.inf
        first = next((i for i, t in enumerate(time) if t >= lo), len(time))
        which = [_stats.parse(s) for s in statistics]
        row = []
        for o in outputs:
            x = [float(v) for v in r[o][first:]]
            row += _stats.compute(x, which)
        hist = None
        if history:
            kinds = {v.name: v.type for v in md.modelVariables}
            ints = [kinds.get(o) in ("Integer", "Enumeration", "Boolean") for o in outputs]
            cols = [[float(v) for v in r[o]] for o in outputs]
            hist = (ints, [[t] + [c[i] for c in cols] for i, t in enumerate(time)])
        return (index, row, "", hist)
    except Exception as e:  # a failed run is a row with its error
        msg = "; ".join(line.strip() for line in str(e).splitlines() if line.strip()) or type(e).__name__
        return (index, None, msg, None)


# ---------------------------------------------------------------- the client side


def history_file(folder, index, runs):
    """`run-<index>.csv` in `folder`, the number zero-padded to the width of the last one."""
    width = len(str(max(runs - 1, 0)))
    return os.path.join(folder, f"run-{index:0{width}d}.csv")


def prepare_histories(folder):
    """Creates `folder` when missing; refuses one that already holds run histories (another
    sweep's), as `wheelroad sweep --histories` does."""
    try:
        os.makedirs(folder, exist_ok=True)
        names = os.listdir(folder)
    except OSError as e:
        raise SpecError(f"--histories {folder}: cannot create the folder: {e}") from None
    for n in sorted(names):
        if n.startswith("run-") and (n.endswith(".csv") or n.endswith(".csv.part")):
            raise SpecError(f"--histories {folder}: the folder already holds run histories ({n}, of another sweep?): "
                            "give a new or an empty folder")


def _write_history(path, outputs, hist):
    """The history CSV (`time,<outputs>`; Reals as Rust writes them, integers as integers),
    through a temporary file renamed into place."""
    ints, rows = hist
    fmt = [fmt_float] + [(lambda x: str(int(x))) if i else fmt_float for i in ints]
    tmp = path[: -len(".csv")] + ".csv.part"
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(",".join(["time"] + list(outputs)) + "\n")
        for r in rows:
            f.write(",".join(g(x) for g, x in zip(fmt, r)) + "\n")
    os.replace(tmp, path)


def table_csv(spec, rows):
    """The CSV text of `wheelroad sweep` for rows (index, values, stats or None, error)."""
    out = [",".join(csv_field(h) for h in spec.header())]
    n = len(spec.stat_columns())
    for index, values, st, err in rows:
        f = [str(index)] + ["" if v is None else csv_field(fmt_param(v)) for v in values]
        if st is not None and not err:
            f += [fmt_float(x) for x in st] + [""]
        else:
            f += [""] * n + [csv_field(err)]
        out.append(",".join(f))
    return "\n".join(out) + "\n"


def sweep(spec, client, on_result=None, histories=None):
    """Runs `spec` (a Spec or a SPEC path) on `client` (a dask.distributed.Client);
    returns (spec, rows) with rows as `table_csv` takes them, in run order.
    `on_result(done, total)` is called after each finished run. With `histories` (a folder),
    each run that succeeds also has its time history written there ([`history_file`]), by
    this process as the runs come in; one that cannot be written makes the run an error row."""
    from dask.distributed import as_completed
    from fmpy import read_model_description

    if not isinstance(spec, Spec):
        spec = read_spec(spec)
    try:
        with open(spec.fmu, "rb") as f:
            fmu_bytes = f.read()
    except OSError as e:
        raise SpecError(f"$.fmu: {spec.fmu}: {e}") from None
    try:
        md = read_model_description(spec.fmu, validate=False)
    except Exception as e:
        raise SpecError(f"$.fmu: {spec.fmu}: {e}") from None
    check_fmu(spec, md)
    if histories is not None:
        prepare_histories(histories)
    shipped = client.scatter(fmu_bytes, broadcast=True)
    cases = spec.expand()
    futures = {}
    for index, values in cases:
        fields = (spec.start, spec.stop, spec.step, spec.from_, tuple(spec.outputs), tuple(spec.statistics),
                  tuple(spec.assignments(values)))
        fut = client.submit(run_case, shipped, fields, index, values, histories is not None,
                            key=f"wheelroad-run-{index}-{id(spec)}", pure=False)
        futures[fut] = (index, values)
    results = {}
    done = 0
    for fut in as_completed(list(futures)):
        index, values = futures[fut]
        try:
            _, st, err, hist = fut.result()
        except Exception as e:  # e.g. KilledWorker after allowed-failures
            st, err, hist = None, f"{type(e).__name__}: {e}", None
        if hist is not None and not err:
            path = history_file(histories, index, len(cases))
            try:
                _write_history(path, spec.outputs, hist)
            except OSError as e:
                st, err = None, f"cannot write the run's history {path}: {e}"
        results[index] = (index, values, st, err)
        done += 1
        if on_result is not None:
            on_result(done, len(cases))
    return spec, [results[i] for i, _ in cases]

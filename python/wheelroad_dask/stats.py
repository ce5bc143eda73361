"""Per-run statistics, the twin of the Rust `wheelroad::sweep::stats` (docs/sweep.md, "Statistics").

Same definitions, same summation order (plain left-to-right loops, not numpy
or Python's compensated `sum`), so the two agree to round-off:
min, max, mean = (1/n) sum x, rms = sqrt((1/n) sum x^2), std = sqrt((1/n) sum (x - mean)^2)
(population), dlc = std / mean (the dynamic load coefficient), final = the last sample,
pQ = the Q-th percentile, linear between order statistics (numpy's "linear").
"""

import math

NAMES = ("min", "max", "mean", "rms", "std", "dlc", "final")


def parse(name):
    """The statistic `name` as (kind, q): kind one of NAMES or 'p' with q in [0, 100]."""
    if name in NAMES:
        return (name, None)
    if name.startswith("p") and len(name) > 1 and name[1] not in "+-":
        try:
            q = float(name[1:])
        except ValueError:
            q = None
        if q is not None and math.isfinite(q) and 0.0 <= q <= 100.0:
            return ("p", q)
    raise ValueError(
        f"{name!r} is not a statistic: give one of {', '.join(NAMES)} or a percentile pQ with 0 <= Q <= 100 (e.g. p95)"
    )


def quantile(sorted_x, q):
    n = len(sorted_x)
    if n == 0:
        return math.nan
    h = min(max(q, 0.0), 1.0) * (n - 1)
    i = math.floor(h)
    if i + 1 >= n:
        return sorted_x[n - 1]
    return sorted_x[i] + (h - i) * (sorted_x[i + 1] - sorted_x[i])


def compute(x, which):
    """The statistics `which` (parsed names) of the float list `x`."""
    if not x:
        return [math.nan] * len(which)
    n = float(len(x))
    mn, mx, s, sq = math.inf, -math.inf, 0.0, 0.0
    for v in x:
        mn = min(mn, v)
        mx = max(mx, v)
        s += v
        sq += v * v
    mean = s / n
    dev = 0.0
    for v in x:
        dev += (v - mean) * (v - mean)
    std = math.sqrt(dev / n)
    srt = None
    out = []
    for kind, q in which:
        if kind == "min":
            out.append(mn)
        elif kind == "max":
            out.append(mx)
        elif kind == "mean":
            out.append(mean)
        elif kind == "rms":
            out.append(math.sqrt(sq / n))
        elif kind == "std":
            out.append(std)
        elif kind == "dlc":
            out.append(std / mean if mean != 0.0 else (math.nan if std == 0.0 else math.copysign(math.inf, mean)))
        elif kind == "final":
            out.append(x[-1])
        else:
            if srt is None:
                srt = sorted(x)
            out.append(quantile(srt, q / 100.0))
    return out

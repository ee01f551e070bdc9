"""Verdicts of a figure from its table and the checks the data file gives it (studies/paper/
figures.json, each figure's "checks"). A check is a claim of the paper in a form a table can
test; it returns a Verdict: "reproduced", "differs" (the kit's numbers contradict the claim
beyond their scatter), "undecided" (too few points or no scatter to tell) or "not run" (cases
missing).

Scatter: a row's seed sd where it has 2 or more seeds, else the figure's pooled coefficient of
variation (root mean square of cov = sd/|mean| over its rows with 2 or more seeds, i.e. the
3-seed ends of each scan) times the row's mean; se = sd/sqrt(n). Two values "differ" when they
are more than Z = 2 combined standard errors apart (about 5 % two-sided for normal scatter);
a trend holds when its end-to-end change exceeds that. One seed per point is the paper's own
practice (issue 22 item 1); the pooled scatter is how such points still get a verdict.
"""
import math
import statistics

Z = 2.0
REPRODUCED, DIFFERS, UNDECIDED, NOT_RUN = "reproduced", "differs", "undecided", "not run"
INCOMPLETE = "incomplete"  # some cases run: the checks over those, provisional


class Verdict:
    def __init__(self, status, text):
        self.status, self.text = status, text

    def as_json(self):
        return {"status": self.status, "text": self.text}


def pooled_cov(rows, q):
    covs = [r[q + "_sd"] / abs(r[q]) for r in rows
            if r.get(q + "_sd") is not None and r.get(q) and (r.get("n") or 0) >= 2]
    return math.sqrt(statistics.fmean(c * c for c in covs)) if covs else None


def se(row, q, cov):
    """Standard error of a row's seed mean of q, or None without any scatter."""
    n = int(row.get("n") or 1)
    sd = row.get(q + "_sd")
    if sd is None or n < 2:
        if cov is None or row.get(q) is None:
            return None
        sd = cov * abs(row[q])
    return sd / math.sqrt(n)


def select(rows, where):
    return [r for r in rows if all(r.get(k) == v for k, v in (where or {}).items())]


def series(rows, key):
    out = {}
    for r in rows:
        out.setdefault(r[key], []).append(r)
    return out


def pct(x):
    return f"{100 * x:+.1f} %"


def g(x):
    return f"{x:.4g}"


def spearman(xs, ys):
    def ranks(v):  # ties share their mean rank
        order = sorted(range(len(v)), key=lambda i: v[i])
        r = [0.0] * len(v)
        k = 0
        while k < len(order):
            j = k
            while j + 1 < len(order) and v[order[j + 1]] == v[order[k]]:
                j += 1
            for i in order[k:j + 1]:
                r[i] = (k + j) / 2.0
            k = j + 1
        return r
    rx, ry = ranks(xs), ranks(ys)
    mx, my = statistics.fmean(rx), statistics.fmean(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sxx = sum((a - mx) ** 2 for a in rx)
    syy = sum((b - my) ** 2 for b in ry)
    return sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else 0.0


def slope(pts):
    mx = statistics.fmean(p[0] for p in pts)
    my = statistics.fmean(p[1] for p in pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else 0.0


def value(rows, c):
    """The kit's seed mean of q against the paper's number (its scatter: paper_cov over
    paper_n packings)."""
    q = c["q"]
    sel = [r for r in select(rows, c.get("where")) if r.get(q) is not None]
    if len(sel) != 1:
        return Verdict(UNDECIDED, f"{q}: {len(sel)} rows match {c.get('where')}")
    r = sel[0]
    paper = c["paper"]
    s_k = se(r, q, pooled_cov(rows, q))
    s_p = c.get("paper_cov", 0) * abs(paper) / math.sqrt(c.get("paper_n", 1))
    d = r[q] - paper
    if s_k is None:
        return Verdict(UNDECIDED, f"{q} = {g(r[q])} against the paper's {g(paper)} "
                       f"({pct(d / paper)}); no seed scatter yet")
    tol = Z * math.hypot(s_k, s_p)
    st = REPRODUCED if abs(d) <= tol else DIFFERS
    extra = ""
    if r.get(q + "_sd") is not None and int(r.get("n") or 1) >= 2:
        extra = f", COV {100 * r[q + '_sd'] / abs(r[q]):.1f} % over {int(r['n'])} seeds"
    return Verdict(st, f"{q} = {g(r[q])}{extra} against the paper's {g(paper)}: {pct(d / paper)}"
                   f" ({'within' if st == REPRODUCED else 'beyond'} {Z:g} combined standard "
                   f"errors, {g(tol)})")


def trend(rows, c):
    """In every series (rows of one case), y changes with x in the direction `sign` from the
    first to the last point by more than its scatter."""
    x, y, sign = c["x"], c["y"], c["sign"]
    cov = pooled_cov(rows, y)
    held, failed, unknown = [], [], []
    for name, rs in series(select(rows, c.get("where")), c.get("per", "case")).items():
        rs = sorted((r for r in rs if r.get(y) is not None and r.get(x) is not None),
                    key=lambda r: r[x])
        if len(rs) < 2:
            continue
        a, b = rs[0], rs[-1]
        sa, sb = se(a, y, cov), se(b, y, cov)
        d = b[y] - a[y]
        tag = f"{name} {g(a[y])} → {g(b[y])}"
        if sa is None or sb is None:
            unknown.append(tag)
        elif sign * d > Z * math.hypot(sa, sb):
            held.append(tag)
        else:
            failed.append(tag)
    what = f"{y} {'rises' if sign > 0 else 'falls'} with {x}"
    if failed:
        return Verdict(DIFFERS, f"{what}: not beyond the scatter in {'; '.join(failed)}"
                       + (f" (holds in {len(held)})" if held else ""))
    if unknown or not held:
        return Verdict(UNDECIDED, f"{what}: {len(held)} series hold, {len(unknown)} without scatter")
    return Verdict(REPRODUCED, f"{what} in every series ({'; '.join(held)})")


def order(rows, c):
    """Across the series, y ordered by the series' parameter `by` (Spearman rho of sign >= 0.8)
    at each value of `at` (one group when absent). y may be "slope:Y:X", the series' fitted
    slope of Y against X."""
    by, y, sign = c["by"], c["y"], c["sign"]
    rows = select(rows, c.get("where"))
    groups = series(rows, c["at"]) if c.get("at") else {"all": rows}
    res, bad = [], []
    for key, rs in sorted(groups.items(), key=lambda kv: str(kv[0])):
        pts = []
        if y.startswith("slope:"):
            _, yy, xx = y.split(":")
            for name, ss in series(rs, "case").items():
                p = [(r[xx], r[yy]) for r in ss if r.get(xx) is not None and r.get(yy) is not None]
                if len(p) >= 2:
                    pts.append((ss[0][by], slope(p)))
        else:
            pts = [(r[by], r[y]) for r in rs if r.get(by) is not None and r.get(y) is not None]
        if len(pts) < 3:
            continue
        rho = spearman([p[0] for p in pts], [p[1] for p in pts])
        label = f"{key}" if c.get("at") else ""
        res.append(f"{c['at'] + ' ' if c.get('at') else ''}{label}: rho {rho:+.2f} ({len(pts)})")
        if sign * rho < 0.8:
            bad.append(res[-1])
    what = f"{y} {'rises' if sign > 0 else 'falls'} with {by}"
    if not res:
        return Verdict(UNDECIDED, f"{what}: fewer than 3 series yet")
    if bad:
        return Verdict(DIFFERS, f"{what}: Spearman rho below 0.8 at {'; '.join(bad)}")
    return Verdict(REPRODUCED, f"{what}: " + "; ".join(res))


def converge(rows, c):
    """The series with `by` >= `above` agree within their scatter at each `at`."""
    by, y = c["by"], c["y"]
    cov = pooled_cov(rows, y)
    rows = [r for r in select(rows, c.get("where")) if r.get(by) is not None and r[by] >= c["above"]]
    out, bad = [], []
    for key, rs in sorted(series(rows, c["at"]).items()):
        rs = [r for r in rs if r.get(y) is not None]
        if len(rs) < 2:
            continue
        lo, hi = min(rs, key=lambda r: r[y]), max(rs, key=lambda r: r[y])
        s1, s2 = se(lo, y, cov), se(hi, y, cov)
        if s1 is None or s2 is None:
            return Verdict(UNDECIDED, f"{y} above {by} {c['above']}: no scatter yet")
        spread = hi[y] - lo[y]
        out.append(f"{g(key)}: spread {pct(spread / hi[y])[1:]}")
        if spread > Z * math.hypot(s1, s2):
            bad.append(out[-1])
    if not out:
        return Verdict(UNDECIDED, f"{y}: fewer than 2 series with {by} ≥ {c['above']} yet")
    if bad:
        return Verdict(DIFFERS, f"{y} with {by} ≥ {c['above']} differ beyond the scatter at "
                       + "; ".join(bad))
    return Verdict(REPRODUCED, f"{y} with {by} ≥ {c['above']} agree within the scatter ("
                   + "; ".join(out) + ")")


def linear(rows, c):
    """One line through every point: R² of the least-squares line >= r2_min."""
    x, y = c["x"], c["y"]
    pts = [(r[x], r[y]) for r in select(rows, c.get("where"))
           if r.get(x) is not None and r.get(y) is not None]
    if len(pts) < c.get("min_points", 5):
        return Verdict(UNDECIDED, f"{y} against {x}: {len(pts)} points, fewer than "
                       f"{c.get('min_points', 5)}")
    b = slope(pts)
    mx = statistics.fmean(p[0] for p in pts)
    my = statistics.fmean(p[1] for p in pts)
    ss = sum((p[1] - my - b * (p[0] - mx)) ** 2 for p in pts)
    st = sum((p[1] - my) ** 2 for p in pts)
    r2 = 1 - ss / st if st > 0 else 0.0
    ok = r2 >= c["r2_min"]
    return Verdict(REPRODUCED if ok else DIFFERS,
                   f"{y} = {g(b)} {x} {my - b * mx:+.4g} over {len(pts)} points, R² = {r2:.3f} "
                   f"({'≥' if ok else '<'} {c['r2_min']})")


def pair(rows, c):
    """num against den (each a `where` selection) at each `at`: kind ratio_max (num/den <=
    max: "much lower"), same (within the scatter) or sum (num = the sum of the dens)."""
    y, at = c["y"], c.get("at", "sigma1")
    cov = pooled_cov(rows, y)
    nums = {r[at]: r for r in select(rows, c["num"]) if r.get(y) is not None}
    dens = [{r[at]: r for r in select(rows, w) if r.get(y) is not None} for w in c["den"]]
    keys = sorted(k for k in nums if all(k in d for d in dens))
    if not keys:
        return Verdict(UNDECIDED, f"{y}: no {at} with both " + " and ".join(
            ", ".join(f"{k} {v}" for k, v in w.items()) for w in [c["num"]] + c["den"]) + " run")
    out, bad, unknown = [], [], []
    for k in keys:
        a = nums[k]
        bs = [d[k] for d in dens]
        b = sum(r[y] for r in bs)
        if c["kind"] == "ratio_max":
            ratio = a[y] / b
            out.append(f"{g(k)}: {g(a[y])} / {g(b)} = {ratio:.2f}")
            if ratio > c["max"]:
                bad.append(out[-1])
            continue
        ss = [se(a, y, cov)] + [se(r, y, cov) for r in bs]
        d = a[y] - b
        out.append(f"{g(k)}: {g(a[y])} against {g(b)} ({pct(d / b)})")
        if None in ss:
            unknown.append(out[-1])
        elif abs(d) > Z * math.sqrt(sum(s * s for s in ss)):
            bad.append(out[-1])
    what = {"ratio_max": f"ratio ≤ {c.get('max')}", "same": "within the scatter",
            "sum": "the sum within the scatter"}[c["kind"]]
    if bad:
        return Verdict(DIFFERS, f"{y}, {what}: not at {at} = " + "; ".join(bad))
    if unknown:
        return Verdict(UNDECIDED, f"{y}, {what}: no scatter yet at {at} = " + "; ".join(unknown))
    return Verdict(REPRODUCED, f"{y}, {what}: " + "; ".join(out))


KINDS = {"value": value, "trend": trend, "order": order, "converge": converge,
         "linear": linear, "ratio_max": pair, "same": pair, "sum": pair}


def figure(fig, rows):
    """(overall, [Verdict per check]) of one figure."""
    missing = fig.get("missing", [])
    if missing and len(missing) == len(fig["cases"]):
        return Verdict(NOT_RUN, "not run yet: " + ", ".join(missing)), []
    vs = []
    for c in fig.get("checks", []):
        v = KINDS[c["kind"]](rows, c)
        v.says = c.get("says", "")
        vs.append(v)
    if missing:
        tally = ", ".join(f"{sum(v.status == k for v in vs)} {k}"
                          for k in (REPRODUCED, DIFFERS, UNDECIDED) if any(v.status == k for v in vs))
        return Verdict(INCOMPLETE, f"provisional ({tally}) on {len(fig['cases']) - len(missing)} "
                       f"of {len(fig['cases'])} cases; not run yet: " + ", ".join(missing)), vs
    if not vs:
        return Verdict(UNDECIDED, "no check of this figure's claim is written yet"), vs
    if any(v.status == DIFFERS for v in vs):
        return Verdict(DIFFERS, "differs: " + "; ".join(v.says or v.text for v in vs
                                                        if v.status == DIFFERS)), vs
    if any(v.status == UNDECIDED for v in vs):
        return Verdict(UNDECIDED, "partly undecided"), vs
    return Verdict(REPRODUCED, "every check holds"), vs

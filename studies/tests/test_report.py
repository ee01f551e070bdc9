#!/usr/bin/env python3
"""ctest study:report — the report's verdicts (studies/report/checks.py) on tables whose answers
are worked out by hand here, and the report written from the paper study's committed tables.
Each case states the numbers it checks; a check that cannot fail is not one."""
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
STUDIES = os.path.dirname(HERE)
TOP = os.path.dirname(STUDIES)
sys.path.insert(0, STUDIES)
from report import checks  # noqa: E402

FAILS = []


def expect(name, got, want):
    if got != want:
        FAILS.append(f"{name}: {got}, want {want}")
        print(f"FAIL {name}: {got}, want {want}")
    else:
        print(f"ok   {name}: {got}")


def row(case, **kw):
    r = {"case": case, "n": 1}
    r.update(kw)
    return r


def main():
    # value: the kit 6 800 +- 200 Pa over 3 seeds (se 115.5) against 6 600 Pa with a COV of
    # 3.4 % over 3 packings (se 129.6): tolerance 2 hypot(115.5, 129.6) = 347 Pa
    c = {"kind": "value", "q": "sigma_u", "where": {"case": "a"}, "paper": 6600, "paper_cov": 0.034,
         "paper_n": 3}
    for v, want in ((6800, checks.REPRODUCED), (6940, checks.REPRODUCED), (6950, checks.DIFFERS),
                    (6250, checks.DIFFERS)):
        got = checks.value([row("a", sigma_u=v, sigma_u_sd=200, n=3)], c).status
        expect(f"value {v} Pa (tolerance 347 Pa)", got, want)
    expect("value of a single seed without any scatter",
           checks.value([row("a", sigma_u=6800)], c).status, checks.UNDECIDED)
    # pooled COV: rows of 3 seeds with covs 0.03 and 0.04 -> sqrt((9 + 16) / 2) e-2 = 0.03536;
    # a 1-seed row of 1000 gets se 35.36
    rows = [row("a", y=100, y_sd=3, n=3), row("b", y=200, y_sd=8, n=3), row("c", y=1000)]
    pc = checks.pooled_cov(rows, "y")
    expect("pooled cov", round(pc, 5), round(math.sqrt((0.03 ** 2 + 0.04 ** 2) / 2), 5))
    expect("se of a 1-seed row from the pooled cov", round(checks.se(rows[2], "y", pc), 3),
           round(1000 * pc, 3))
    # trend: 1 -> 1.3 with sd 0.1 over 3 seeds (se 0.0577, tolerance 0.163) rises; 1 -> 1.1 not
    t = {"kind": "trend", "x": "s", "y": "y", "sign": 1}
    up = [row("a", s=1, y=1.0, y_sd=0.1, n=3), row("a", s=2, y=1.3, y_sd=0.1, n=3)]
    flat = [row("b", s=1, y=1.0, y_sd=0.1, n=3), row("b", s=2, y=1.1, y_sd=0.1, n=3)]
    expect("trend 1 -> 1.3 (tolerance 0.163)", checks.trend(up, t).status, checks.REPRODUCED)
    expect("trend 1 -> 1.1 (tolerance 0.163)", checks.trend(flat, t).status, checks.DIFFERS)
    expect("trend falls, claimed rises", checks.trend(up, dict(t, sign=-1)).status, checks.DIFFERS)
    # order: y = lp^2 over 4 cases is ranked like lp (rho 1); one swap of 4 gives rho 0.8
    o = {"kind": "order", "by": "lp", "y": "y", "sign": 1}
    sq = [row(f"c{i}", lp=i, y=i * i) for i in range(4)]
    expect("order rho 1", checks.order(sq, o).status, checks.REPRODUCED)
    sw = [row(f"c{i}", lp=i, y=v) for i, v in enumerate((0, 2, 1, 3))]
    expect("order with one swap (rho 0.8)", checks.order(sw, o).status, checks.REPRODUCED)
    sw2 = [row(f"c{i}", lp=i, y=v) for i, v in enumerate((1, 0, 3, 2))]
    expect("order with two swaps (rho 0.6)", checks.order(sw2, o).status, checks.DIFFERS)
    expect("spearman of (0,2,1,3)", round(checks.spearman([0, 1, 2, 3], [0, 2, 1, 3]), 6), 0.8)
    # ties share their mean rank: x (0, 1, 1, 2) against y (0, 1, 2, 3): ranks (0, 1.5, 1.5, 3),
    # rho = 4.5 / sqrt(4.5 * 5) = 0.948683
    expect("spearman with a tie", round(checks.spearman([0, 1, 1, 2], [0, 1, 2, 3]), 6), 0.948683)
    # slope order: series whose fitted slopes are 1, 2, 3 rise with lp
    sl = [row(f"c{k}", lp=k, s=s, y=k * s) for k in (1, 2, 3) for s in (1, 2, 3)]
    expect("order of slopes", checks.order(sl, {"kind": "order", "by": "lp", "y": "slope:y:s",
                                                "sign": 1}).status, checks.REPRODUCED)
    # linear: points on y = 2x + 1 (R^2 = 1); alternating +-1 about a flat line (R^2 = 0)
    lin = {"kind": "linear", "x": "x", "y": "y", "r2_min": 0.9}
    expect("linear exact", checks.linear([row("a", x=i, y=2 * i + 1) for i in range(6)], lin).status,
           checks.REPRODUCED)
    expect("linear none", checks.linear([row("a", x=i, y=(-1) ** i) for i in range(6)], lin).status,
           checks.DIFFERS)
    # sum: both = 10.2 +- 0.3 (3 seeds) against 4 + 6 (+-0.2 each, 3 seeds): tolerance
    # 2 sqrt(0.3^2 + 2 0.2^2) / sqrt(3) = 0.48; 11 is beyond
    s = {"kind": "sum", "y": "y", "num": {"case": "both"}, "den": [{"case": "f0"}, {"case": "kadh"}]}
    parts = [row("f0", s1=1, y=4, y_sd=0.2, n=3), row("kadh", s1=1, y=6, y_sd=0.2, n=3)]
    s = dict(s, at="s1")
    expect("sum 10.2 against 4 + 6", checks.pair(parts + [row("both", s1=1, y=10.2, y_sd=0.3, n=3)],
                                                 s).status, checks.REPRODUCED)
    expect("sum 11 against 4 + 6", checks.pair(parts + [row("both", s1=1, y=11, y_sd=0.3, n=3)],
                                               s).status, checks.DIFFERS)
    # ratio_max: 9 / 17 = 0.53 <= 0.8; 17.7 / 17.3 = 1.02 > 0.8
    r = {"kind": "ratio_max", "y": "y", "num": {"fl": "tn"}, "den": [{"fl": "eq"}], "max": 0.8,
         "at": "s1"}
    expect("ratio 0.53", checks.pair([row("a", fl="tn", s1=1, y=9), row("b", fl="eq", s1=1, y=17)],
                                     r).status, checks.REPRODUCED)
    expect("ratio 1.02", checks.pair([row("a", fl="tn", s1=1, y=17.7),
                                      row("b", fl="eq", s1=1, y=17.3)], r).status, checks.DIFFERS)
    # a figure with every case missing is not run; with some, incomplete
    fig = {"id": "x", "cases": ["a", "b"], "missing": ["a", "b"], "checks": [t]}
    expect("figure not run", checks.figure(fig, [])[0].status, checks.NOT_RUN)
    expect("figure incomplete", checks.figure(dict(fig, missing=["b"]), up)[0].status,
           checks.INCOMPLETE)
    expect("figure reproduced", checks.figure(dict(fig, missing=[]), up)[0].status,
           checks.REPRODUCED)
    # the report from the committed paper tables: one section per figure of the data file
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "paper.md")
        p = subprocess.run([sys.executable, os.path.join(STUDIES, "paper_report.py"),
                            os.path.join(STUDIES, "paper", "figures.json"),
                            os.path.join(TOP, "reports", "paper", "tables"),
                            os.path.join(TOP, "reports", "paper", "runs"), out],
                           capture_output=True, text=True)
        expect("paper_report.py exit", p.returncode, 0)
        if p.returncode == 0:
            text = open(out).read()
            import json
            ids = [f["id"] for f in json.load(open(os.path.join(STUDIES, "paper", "figures.json")))["figures"]]
            expect("a section per figure", sum(f"## Fig. {i} —" in text for i in ids), len(ids))
            expect("a verdict per figure", text.count("**Verdict: "), len(ids))
    if FAILS:
        print(f"{len(FAILS)} failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

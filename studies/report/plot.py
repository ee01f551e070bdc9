"""Each figure's plot in the paper's axes, from its table (and, where the figure is of curves,
the published runs' thinned curves), as the data file's "plot" block says:
  {"panels": [{"x": col, "y": col, "series": col, "where": {col: value}, "xscale": k,
               "yscale": k, "xlabel": s, "ylabel": s, "xlog": bool, "fit": bool, "lines": bool}],
   "curves": {"file": "confined.csv", "x": col, "y": col, "xscale": k, "yscale": k,
              "xlabel": s, "ylabel": s}}
Error bars: the seed sd where a point has 2 or more seeds."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import load  # noqa: E402


def points(p, rows, ax):
    rows = [r for r in rows if all(r.get(k) == v for k, v in p.get("where", {}).items())]
    x, y = p["x"], p["y"]
    kx, ky = p.get("xscale", 1.0), p.get("yscale", 1.0)
    groups = {}
    for r in rows:
        if r.get(x) is None or r.get(y) is None:
            continue
        groups.setdefault(r.get(p.get("series", "case")), []).append(r)
    allpts = []
    for key, rs in sorted(groups.items(), key=lambda kv: str(kv[0])):
        rs.sort(key=lambda r: r[x])
        xs = [r[x] * kx for r in rs]
        ys = [r[y] * ky for r in rs]
        es = [(r.get(y + "_sd") or 0) * ky if (r.get("n") or 1) >= 2 else 0 for r in rs]
        ax.errorbar(xs, ys, yerr=es, marker="o", ms=4, capsize=2,
                    ls="-" if p.get("lines", True) else "none", label=str(key))
        allpts += list(zip(xs, ys))
    if p.get("fit") and len(allpts) >= 3:
        n = len(allpts)
        mx = sum(a for a, _ in allpts) / n
        my = sum(b for _, b in allpts) / n
        sxx = sum((a - mx) ** 2 for a, _ in allpts)
        if sxx > 0:
            b = sum((a - mx) * (c - my) for a, c in allpts) / sxx
            lo, hi = min(a for a, _ in allpts), max(a for a, _ in allpts)
            ax.plot([lo, hi], [my + b * (lo - mx), my + b * (hi - mx)], "k--", lw=1, label="fit")
    if p.get("xlog"):
        ax.set_xscale("log")
    ax.set_xlabel(p.get("xlabel", x))
    ax.set_ylabel(p.get("ylabel", y))
    if groups:
        ax.legend(fontsize=7)


def curves(fig, runs, ax):
    c = fig["plot"]["curves"]
    kx, ky = c.get("xscale", 1.0), c.get("yscale", 1.0)
    for case in fig["cases"]:
        files = load.curve_files(runs, case, c["file"])
        if not files:
            continue
        # the top sigma1 of the lowest seed: the levels share one loading path, and the figure
        # compares cases
        rel = max(files, key=lambda r: float(r.split("/")[1][5:-3]) if r.count("/") == 2 else 0)
        col = load.curve(runs, case, rel)
        if c["x"] in col and c["y"] in col:
            ax.plot([v * kx for v in col[c["x"]]], [v * ky for v in col[c["y"]]], lw=0.8,
                    label=f"{case} ({rel.split('/')[1] if '/' in rel else rel})")
    ax.set_xlabel(c.get("xlabel", c["x"]))
    ax.set_ylabel(c.get("ylabel", c["y"]))
    if ax.lines:
        ax.legend(fontsize=6)


def figure(fig, rows, runs, out_dir):
    """Writes out_dir/fig-<id>.png; returns its path, or None when there is nothing to plot."""
    if "plot" not in fig or not rows:
        return None
    panels = fig["plot"].get("panels", [])
    n = len(panels) + ("curves" in fig["plot"])
    f, axes = plt.subplots(1, n, figsize=(5 * n, 4), squeeze=False)
    axes = list(axes[0])
    for p, ax in zip(panels, axes):
        points(p, rows, ax)
    if "curves" in fig["plot"]:
        curves(fig, runs, axes[-1])
    f.suptitle(f"Fig. {fig['id']}: {fig['title']} (demkit, paper size)", fontsize=9)
    f.tight_layout()
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, f"fig-{fig['id']}.png")
    f.savefig(path, dpi=110)
    plt.close(f)
    return path

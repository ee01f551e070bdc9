"""What the report reads: the tables' index (studies/tables.py), each figure's table as rows of
numbers, and a published run's thinned curves. Nothing here computes a verdict."""
import csv
import json
import os

TEXT = {"case", "friction_limit", "peak_reached"}


def number(k, v):
    if k in TEXT:
        return v
    if v == "":
        return None
    try:
        return float(v)
    except ValueError:
        return v


def index(tables):
    with open(os.path.join(tables, "index.json")) as f:
        return json.load(f)


def table(tables, fig):
    """The rows of a figure's table, numbers as floats, empty cells None."""
    p = os.path.join(tables, fig["table"])
    if not os.path.exists(p):
        return []
    with open(p) as f:
        return [{k: number(k, v) for k, v in r.items()} for r in csv.DictReader(f)]


def curve(runs, case, name):
    """A published run's thinned curve (runs/<case>/<name>, e.g. seed1/sigma16kPa/confined.csv),
    as columns of floats; {} when it is not published."""
    p = os.path.join(runs, case, name)
    if not os.path.exists(p):
        return {}
    with open(p) as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for r in rows:
        for k, v in r.items():
            try:
                cols.setdefault(k, []).append(float(v))
            except (TypeError, ValueError):
                pass
    return cols


def curve_files(runs, case, leaf):
    """The published curve files named leaf (confined.csv, ...) of a case, relative to its run."""
    out = []
    top = os.path.join(runs, case)
    for d, _, files in os.walk(top):
        if leaf in files:
            out.append(os.path.relpath(os.path.join(d, leaf), top))
    return sorted(out)


def meta(runs, case):
    p = os.path.join(runs, case, "meta.json")
    if not os.path.exists(p):
        return {}
    with open(p) as f:
        return json.load(f)

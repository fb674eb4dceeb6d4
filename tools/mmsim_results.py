"""Readers for the files mmsim writes, shared by the tools (report.py, paper_tables.py,
plot_figures.py, plot_paths.py). Standard library only, so the report's tables need no numpy.

- metrics.csv (one per run folder): a header row of metric names and one row of numbers.
- timeseries.csv (one per run folder): a header row of column names, then one row of numbers
  per control period.
- Result tables with a header row and one row per run: runs.csv (`mmsim reproduce`),
  suite_summary.csv (`mmsim suite`), sweep.csv (`mmsim sweep`). Their cells stay strings: the
  columns differ per table, and a cell may be empty or "-" where a run has no value.

A file that is there but malformed raises ResultsError, whose message names the file, the line
and, where there is one, the column; each tool decides whether that stops it or only leaves a
gap. A missing file is not an error here (None), because a failed run has no metrics.
"""
import csv
import os


class ResultsError(Exception):
    """A results file that exists but cannot be read; the message says where and why."""


def _number(path, line, column, text):
    try:
        return float(text)
    except ValueError:
        raise ResultsError(f"{path}:{line}: column '{column}': expected a number, found "
                           f"'{text}'") from None


def _rows(path):
    """The rows of a CSV file as (line number, cells), blank lines left out (as
    csv.DictReader does)."""
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            return [(reader.line_num, row) for row in reader if row]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise ResultsError(f"{path}: cannot be read: {e}") from None


def read_metrics(path):
    """{metric name: value} of a run's metrics.csv; None when there is no such file."""
    if not os.path.isfile(path):
        return None
    rows = _rows(path)
    if len(rows) != 2 or len(rows[0][1]) != len(rows[1][1]):
        raise ResultsError(f"{path}: expected a header row and one value row")
    (_, names), (line, values) = rows
    return {k: _number(path, line, k, v) for k, v in zip(names, values)}


def read_timeseries(path):
    """(column names, rows of floats) of a run's timeseries.csv; None when there is no such
    file. Every row has one value per column."""
    if not os.path.isfile(path):
        return None
    rows = _rows(path)
    if not rows:
        raise ResultsError(f"{path}: empty (expected a header row)")
    header = rows[0][1]
    data = []
    for line, row in rows[1:]:
        if len(row) != len(header):
            raise ResultsError(f"{path}:{line}: {len(row)} values for {len(header)} columns")
        data.append([_number(path, line, k, v) for k, v in zip(header, row)])
    return header, data


def read_table(path, required=()):
    """The rows of a result table (runs.csv, suite_summary.csv, sweep.csv) as dicts of strings,
    keyed by the header; None when there is no such file. Every row has one cell per column,
    and the header has every column named in `required`."""
    if not os.path.isfile(path):
        return None
    rows = _rows(path)
    if not rows:
        raise ResultsError(f"{path}: empty (expected a header row)")
    line, header = rows[0]
    missing = [c for c in required if c not in header]
    if missing:
        raise ResultsError(f"{path}:{line}: no column {', '.join(missing)} (the header has "
                           f"{', '.join(header)})")
    out = []
    for line, row in rows[1:]:
        if len(row) != len(header):
            raise ResultsError(f"{path}:{line}: {len(row)} cells for {len(header)} columns")
        out.append(dict(zip(header, row)))
    return out


def read_results_dir(top):
    """{run name: metrics} of a results folder with one run folder per scenario (as `mmsim
    suite` writes them), in name order; folders without a metrics.csv are left out."""
    if not os.path.isdir(top):
        raise ResultsError(f"no such folder: {top}")
    out = {}
    for name in sorted(os.listdir(top)):
        metrics = read_metrics(os.path.join(top, name, "metrics.csv"))
        if metrics is not None:
            out[name] = metrics
    return out


def mean_metrics(dirs):
    """Each run's metrics averaged over the results folders that have the run (one folder per
    noise seed, say): ({run name: {metric: mean}}, {run name: number of folders})."""
    sums, counts = {}, {}
    for top in dirs:
        for name, values in read_results_dir(top).items():
            acc = sums.setdefault(name, {})
            for key, value in values.items():
                acc[key] = acc.get(key, 0.0) + value
            counts[name] = counts.get(name, 0) + 1
    return {n: {k: v / counts[n] for k, v in m.items()} for n, m in sums.items()}, counts

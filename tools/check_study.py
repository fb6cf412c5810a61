#!/usr/bin/env python3
"""Check a Monte Carlo study's output directory with pyarrow, independently of narrows.

Usage: check_study.py DIR

- runs.parquet reads with pyarrow; its row count is the study's (metadata narrows.runs), its run
  ids are 0..N-1 in order, and its columns have the documented types;
- the shard files, read together as one pyarrow dataset (a glob of shards, as DuckDB or Polars
  would), hold the same rows;
- summary.json's probabilities are the event counts over the completed runs, recomputed here.
"""
import json
import sys
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.dataset as ds
import pyarrow.parquet as pq


def main(d: Path) -> None:
    runs = pq.read_table(d / "runs.parquet")
    meta = pq.read_metadata(d / "runs.parquet").metadata
    n = int(meta[b"narrows.runs"])
    assert runs.num_rows == n, (runs.num_rows, n)
    assert runs.column("run").to_pylist() == list(range(n)), "run ids are not 0..N-1"
    want = {
        "run": pa.int64(), "seed": pa.int64(), "status": pa.string(), "contact": pa.bool_(),
        "min_separation_m": pa.float64(), "dcpa_m": pa.float64(), "a_peak_sway_n": pa.float64(),
        "b_max_sinkage_m": pa.float64(), "a_min_ukc_m": pa.float64(), "speed_a_kn": pa.float64(),
    }
    for name, t in want.items():
        assert runs.schema.field(name).type == t, (name, runs.schema.field(name).type)
    files = sorted(str(p) for p in (d / "shards").glob("shard-*.parquet"))
    shards = ds.dataset(files, format="parquet").to_table().sort_by("run")
    assert shards.num_rows == n, (shards.num_rows, n)
    for name in ["run", "contact", "min_separation_m", "a_peak_sway_n"]:
        a, b = runs.column(name), shards.column(name)
        assert pc.all(pc.or_(pc.equal(a, b), pc.and_(pc.is_nan(a), pc.is_nan(b))) if pa.types.is_floating(a.type) else pc.equal(a, b)).as_py(), name
    s = json.loads((d / "summary.json").read_text())
    done = runs.filter(pc.equal(runs.column("status"), "completed"))
    assert s["completed"] == done.num_rows
    for e in ["contact", "grounding", "bank_contact", "near_miss"]:
        k = pc.sum(pc.cast(done.column(e), pa.int64())).as_py() or 0
        p = s["probabilities"][e]
        assert p["events"] == k and p["runs"] == done.num_rows, (e, p, k)
        if done.num_rows:
            assert abs(p["estimate"] - k / done.num_rows) < 1e-12, (e, p)
            assert p["low_95"] <= p["estimate"] <= p["high_95"], (e, p)
    print(f"{d}: {n} runs, {done.num_rows} completed, summary and shards agree (pyarrow {pa.__version__})")


if __name__ == "__main__":
    main(Path(sys.argv[1]))

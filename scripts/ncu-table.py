#!/usr/bin/env python3
"""The table the profile stage (scripts/gpu/profile.sh) prints, from Nsight Compute's CSVs (--page raw: a header line
of metric names, a line of units, a line of values; one file a kernel, named after it).

usage: ncu-table.py FOLDER   (every FOLDER/*.csv but *.details.csv)
"""
import csv, glob, os, sys

rows = []
for path in sorted(glob.glob(os.path.join(sys.argv[1], "*.csv"))):
    if path.endswith(".details.csv"):
        continue
    lines = [l for l in open(path) if l.startswith('"')]
    if len(lines) < 3:
        continue
    head, units, vals = list(csv.reader(lines[:3]))
    r = {}
    for k, v in zip(head, vals):
        try:
            r[k] = float(v.replace(",", ""))
        except ValueError:
            pass
    # ncu 2025 writes "ns"; older ones wrote "nsecond".
    scale = {"ns": 1e-3, "nsecond": 1e-3, "us": 1.0, "usecond": 1.0, "ms": 1e3, "msecond": 1e3}.get(
        dict(zip(head, units)).get("gpu__time_duration.sum"), float("nan"))
    r["time_us"] = r.get("gpu__time_duration.sum", float("nan")) * scale
    rows.append((os.path.basename(path)[:-4], r))
if not rows:
    sys.exit(0)
def g(r, k):
    return r.get(k, float("nan"))
cols = [("us", "time_us"), ("SM busy%", "sm__cycles_active.avg.pct_of_peak_sustained_elapsed"),
        ("issue%", "smsp__issue_active.avg.pct_of_peak_sustained_active"), ("IPC", "sm__inst_executed.avg.per_cycle_active"),
        ("occ%", "sm__warps_active.avg.pct_of_peak_sustained_active"), ("lanes", "smsp__thread_inst_executed_per_inst_executed.ratio"),
        ("fma%", "sm__pipe_fma_cycles_active.avg.pct_of_peak_sustained_active"), ("xu%", "sm__inst_executed_pipe_xu.avg.pct_of_peak_sustained_active"),
        ("dram%", "dram__throughput.avg.pct_of_peak_sustained_elapsed"), ("regs", "launch__registers_per_thread"),
        ("waves", "launch__waves_per_multiprocessor"), ("cyc/inst", "smsp__average_warp_latency_per_inst_issued.ratio")]
print("%-22s" % "kernel" + "".join("%10s" % c[0] for c in cols))
for name, r in rows:
    print("%-22s" % name + "".join("%10.2f" % g(r, k) for _, k in cols))
stall_keys = sorted({k for _, r in rows for k in r if "issue_stalled" in k})
print("\nstall cycles per issued instruction (the largest five)")
for name, r in rows:
    s = sorted(((g(r, k), k.split("stalled_")[1].split("_per_issue")[0]) for k in stall_keys), reverse=True)[:5]
    print("%-22s " % name + "  ".join("%s %.2f" % (n, v) for v, n in s))

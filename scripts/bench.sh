#!/usr/bin/env bash
# `make bench`: runs every Google Benchmark program in bench/ (median of 5 repetitions)
# and writes the results as JSON under out/bench/, with the machine and date, for
# docs/performance.md. Run it on an idle machine: timings taken under load mislead.
#
# `bash scripts/bench.sh BUILD frequency`: only the unsymmetric frequency solve of issue 3
# (bench_bem BM_FrequencyFull: 500-4000 panels, 1 and 2 threads, zgetrf timed beside each
# solve) and the Green-function evaluations (bench_green), then the table of
# total/zgetrf per size and thread count, double and single precision (docs/performance_bem.md).
# About 3-4 minutes idle.
#
# `bash scripts/bench.sh BUILD timedomain`: the time-domain step of issue 11 on one core
# (OMP_NUM_THREADS=1): bench_timedomain (the 12 × 12 memory alone) and bench_timedomain_ships
# (two ships from a BEM database: the whole step and its elements; docs/performance.md). About
# 3 minutes, half of it the BEM set-up.
set -euo pipefail
BUILD=${1:-build}
WHAT=${2:-all}
OUT=out/bench
mkdir -p "$OUT"
{ date -u; uptime; lscpu | head -15; ldd "$BUILD/bench_bem" | grep -E 'openblas|lapack'; } > "$OUT/machine.txt"
if [ "$WHAT" = frequency ]; then
  "$BUILD/bench_green" --benchmark_filter='evaluate' --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true --benchmark_out="$OUT/bench_green_evaluate.json" \
    --benchmark_out_format=json
  "$BUILD/bench_bem" --benchmark_filter='BM_FrequencyFull' --benchmark_out="$OUT/bench_bem_frequency.json" \
    --benchmark_out_format=json
  python3 - "$OUT/bench_bem_frequency.json" <<'PY'
import json, sys
rows = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"]
print("\nmedians (wall clock); ratio = (assembly + LU + solves) / zgetrf alone at the same N and threads")
print(f"{'panels':>7} {'lid':>4} {'prec':>6} {'N':>6} {'thr':>4} {'assembly s':>11} {'LU s':>8} {'solves s':>9} {'total s':>8} "
      f"{'zgetrf s':>9} {'ratio':>6} {'(asm+sol)/LU':>13} {'peak MB':>8} {'2 mat MB':>9}")
for b in rows:
    lid = b["name"].split("/")[3]
    prec = "single" if b["name"].split("/")[4] == "1" else "double"
    print(f"{int(b['panels']):7d} {lid:>4} {prec:>6} {int(b['unknowns']):6d} {int(b['threads']):4d} {b['assembly_s']:11.4f} "
          f"{b['lu_s']:8.4f} {b['solve_s']:9.4f} {b['total_s']:8.4f} {b['zgetrf_s']:9.4f} {b['ratio']:6.2f} "
          f"{b['asm_solve_over_lu']:13.2f} {b['peak_rss_MB']:8.0f} {b['matrices_MB']:9.0f}")
PY
  echo "results in $OUT/ (machine, date and load in $OUT/machine.txt)"
  exit 0
fi
if [ "$WHAT" = timedomain ]; then
  for b in bench_timedomain bench_timedomain_ships; do
    echo "== $b"
    OMP_NUM_THREADS=1 "$BUILD/$b" --benchmark_out="$OUT/$b.json" --benchmark_out_format=json
  done
  echo "results in $OUT/ (machine, date and load in $OUT/machine.txt)"
  exit 0
fi
for b in bench_green bench_finite_depth bench_bem bench_mbd; do
  if [ -x "$BUILD/$b" ]; then
    echo "== $b"
    "$BUILD/$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
      --benchmark_out="$OUT/$b.json" --benchmark_out_format=json
  fi
done
echo "results in $OUT/ (machine and date in $OUT/machine.txt)"

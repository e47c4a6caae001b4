#!/usr/bin/env bash
# Strong scaling of `vca verify` over MPI ranks (issue 18): 50 candidates spread along the paper
# case's NSGA-II front, 14 screening positions each, on 1 rank x 1 thread, 1 rank x 2 threads
# and 2 ranks x 1 thread; the outputs are compared (byte-identical but for wall_s), the per-item
# cost distribution is read from verification.csv, and the expected efficiency at 64 and 512
# ranks is computed by replaying the dynamic hand-out (rank 0 gives the next item to the first
# idle rank) with those measured costs (docs/performance.md, "MPI").
#   bench/mpi_scaling.sh [BUILD_DIR = build] [CANDIDATES = 50] [POSITIONS = 14]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
K=${2:-50}
P=${3:-14}
vca="$build/app/vca"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mpirun_=(mpirun -np 2 --oversubscribe --allow-run-as-root)

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
"$vca" -q optimize cases/paper_cvca.toml -o "$tmp/opt"
args=(verify cases/paper_cvca.toml --pareto "$tmp/opt/pareto.csv" --rows "spread:$K" --positions "$P")
timed() {  # label, command... -> "wall_s LABEL SECONDS"
  local label=$1
  shift
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null
  t1=$(date +%s.%N)
  echo "wall_s $label $(echo "$t1 - $t0" | bc)"
}
timed "1 rank x 1 thread" "$vca" -q "${args[@]}" --threads 1 -o "$tmp/r1t1" | tee "$tmp/times"
timed "1 rank x 2 threads" "$vca" -q "${args[@]}" --threads 2 -o "$tmp/r1t2" | tee -a "$tmp/times"
timed "2 ranks x 1 thread" "${mpirun_[@]}" "$vca" -q "${args[@]}" --threads 1 -o "$tmp/r2t1" | tee -a "$tmp/times"
# Launch overhead: the same one-candidate, two-position job in one process and on 2 ranks.
timed "launch 1 rank" "$vca" -q verify cases/paper_cvca.toml --positions 2 -o "$tmp/s1" | tee -a "$tmp/times"
timed "launch 2 ranks" "${mpirun_[@]}" "$vca" -q verify cases/paper_cvca.toml --positions 2 -o "$tmp/s2" | tee -a "$tmp/times"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
for d in r1t2 r2t1; do
  if diff <(sed 's/,[^,]*$//' "$tmp/r1t1/verification.csv") <(sed 's/,[^,]*$//' "$tmp/$d/verification.csv") > /dev/null &&
     diff <(grep -v '"wall_s"\|"threads"' "$tmp/r1t1/verify.json") <(grep -v '"wall_s"\|"threads"' "$tmp/$d/verify.json") > /dev/null; then
    echo "outputs of $d: identical to 1 rank x 1 thread (but wall_s and verify.json settings.threads)"
  else
    echo "outputs of $d: DIFFER"
  fi
done

python3 - "$tmp/r1t1/verification.csv" "$tmp/times" <<'PY'
import csv, statistics, sys, heapq
rows = list(csv.DictReader(open(sys.argv[1])))
c = [float(r["wall_s"]) for r in rows]
t = {" ".join(l.split()[1:-1]): float(l.split()[-1]) for l in open(sys.argv[2])}
q = sorted(c)
pct = lambda p: q[min(len(q) - 1, int(p * (len(q) - 1) + 0.5))]
print(f"per-item cost (1 thread) over {len(c)} candidates: min {q[0]:.2f} s, median {statistics.median(c):.2f} s, "
      f"p90 {pct(0.9):.2f} s, max {q[-1]:.2f} s, mean {statistics.mean(c):.2f} s, max/min {q[-1] / q[0]:.1f}")
t1 = t["1 rank x 1 thread"]
for k in ("1 rank x 2 threads", "2 ranks x 1 thread"):
    print(f"{k}: speed-up {t1 / t[k]:.2f}, efficiency {t1 / t[k] / 2:.2f}")

def makespan(costs, ranks, startup=0.0, per_item=0.0):
    # The dynamic hand-out in item order: each item goes to the rank that is idle first.
    idle = [startup] * ranks
    heapq.heapify(idle)
    for x in costs:
        heapq.heappush(idle, heapq.heappop(idle) + x + per_item)
    return max(idle)

startup = max(0.0, t["launch 2 ranks"] - t["launch 1 rank"])  # mpirun, MPI_Init, every rank reading the case
front = [c[i % len(c)] for i in range(918)]  # the paper's whole front: 918 designs, the measured costs cycled
for name, items in ((f"{len(c)} candidates", c), ("918 candidates (whole front)", front)):
    for R in (2, 64, 512):
        m = makespan(items, R, startup)
        lpt = makespan(sorted(items, reverse=True), R, startup)  # costliest first (not implemented)
        print(f"{name}, {R} ranks: makespan {m:.1f} s, efficiency {sum(items) / (R * m):.2f} "
              f"(bound T_start + W/R + c_max = {startup + sum(items) / R + max(items):.1f} s); costliest first: {lpt:.1f} s, "
              f"efficiency {sum(items) / (R * lpt):.2f}")
print(f"launch overhead of 2 ranks (measured, used as the start-up of every replay): {startup:.2f} s")
PY

#!/usr/bin/env bash
# The end-to-end run of benches/tatra815_c.rs timed from the shell for several builds at once:
#   bash benches/e2e_ab.sh RUNS WHEELROAD:FMU [WHEELROAD:FMU ...]
# runs `WHEELROAD simulate FMU --stop 1000 --step 0.001 --set solver.step=0.0005
# --record tyre.frontRight.Fz --output F` (F new) RUNS times for each pair, interleaved (this host drifts
# by 10 % from one minute to the next, so separate series are not comparable), and prints the
# minimum, median and maximum wall time of each pair [ms], and for every pair after the first the
# median and quartiles of its per-round ratio to the first. docs/benchmarks.md quotes it.
set -euo pipefail
runs=${1:?usage: e2e_ab.sh RUNS WHEELROAD:FMU [WHEELROAD:FMU ...]}
shift
[ $# -ge 1 ] || { echo "usage: e2e_ab.sh RUNS WHEELROAD:FMU [WHEELROAD:FMU ...]" >&2; exit 2; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for _ in $(seq "$runs"); do
  j=0
  for pair in "$@"; do
    bin=${pair%%:*} fmu=${pair#*:}
    rm -f "$dir/out$j.csv" # into a new file, as benches/tatra815_c.rs times it
    s=$(date +%s%N)
    "$bin" simulate "$fmu" --stop 1000 --step 0.001 --set solver.step=0.0005 \
      --record tyre.frontRight.Fz --output "$dir/out$j.csv" > /dev/null
    e=$(date +%s%N)
    echo $(( (e - s) / 1000 )) >> "$dir/t$j"
    j=$((j + 1))
  done
done
j=0
for pair in "$@"; do
  sort -n "$dir/t$j" | awk -v n="$pair" '{a[NR] = $1 / 1000} END {printf "%s: min %.1f, median %.1f, max %.1f ms\n", n, a[1], a[int((NR + 1) / 2)], a[NR]}'
  if [ "$j" -gt 0 ]; then
    # Each round's time over the first pair's in the same round (runs seconds apart share the
    # host's state, which drifts between rounds): median and quartiles of the ratios.
    paste "$dir/t$j" "$dir/t0" | awk '{print $1 / $2}' | sort -g |
      awk '{r[NR] = $1} END {printf "  against the first, per round: median %.3f, quartiles %.3f-%.3f\n", r[int((NR + 1) / 2)], r[int((NR + 3) / 4)], r[int((3 * NR + 3) / 4)]}'
  fi
  j=$((j + 1))
done

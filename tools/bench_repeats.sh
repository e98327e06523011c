#!/usr/bin/env bash
# Repeats the benchmark rows that the targets of doc/performance.md name,
# each in its own process, ROUNDS times (default 3), beside the roofline
# probe and the fork-join cost: one process per row is within 25 % of the
# next on this shared host, so a target is judged on several.
#   tools/bench_repeats.sh [ROUNDS]        (after: cmake --build build --target fdem_bench roofline_probe)
set -euo pipefail
cd "$(dirname "$0")/../build"
date -u
for i in 1 2 3; do ./roofline_probe | tail -1; done
./fdem_bench --fork-join
for r in $(seq "${1:-3}"); do
  for sc in "elastic 316 8000000" "fracturable 100 4000000" \
            "fracturable 316 8000000" "cracked_cohesive 100 2000000" \
            "cracked 100 2000000" "rubble 25 4000000" \
            "planar_slide 25 6000000" "rockfall 25 6000000"; do
    # ROW triangles nodes ns_1thread ns_2threads rss_MB pairs ns_per_pair
    #     speed-up (sums of the 1,2,2,1,1,2,2,1 windows)
    echo "$sc: $(./fdem_bench --scene $sc 2>/dev/null | tail -1)"
  done
done
date -u

#!/usr/bin/env bash
# The fleet's batch (issue 24): N merged letters queued on a fresh SQLite file and written by K
# `penscript worker --vm` processes, for each K given. Per K: the batch's makespan in machine time
# (the busiest machine's sum of its letters' machine times, as its worker reports each one: the
# VM's simulated clock less its waits for the host, so not the wall clock's noise), the sum over
# all letters, the speed-up over the first K, the makespan that list scheduling the first run's
# letter times in queue order onto K machines gives (each letter to the machine free first, as
# the workers claim: the figure without the host's noise), and the wall time of the batch.
#   bench/fleet_batch.sh [--penscript BIN] [--letters 40] [--speed 100] [--machines "1 2 4"]
# From the repository root; prints a Markdown table. When a worker fails or a letter is missing,
# its folder of logs is kept and named.
set -euo pipefail
bin=build/release/penscript letters=40 speed=100 machines="1 2 4"
while [ $# -gt 0 ]; do
  case $1 in
  --penscript) bin=$2 ;;
  --letters) letters=$2 ;;
  --speed) speed=$2 ;;
  --machines) machines=$2 ;;
  *) echo "fleet_batch: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_DATA_HOME=$work/xdg
printf 'Hi {{name}}!\n' >"$work/t.txt"
{ echo name; for i in $(seq 0 $((letters - 1))); do echo "N$i"; done; } >"$work/d.csv"
"$bin" merge --template "$work/t.txt" --data "$work/d.csv" --format card-a7 --engine font \
  --seed 3 --json "$work/docs.json" >/dev/null 2>&1

echo "| machines | makespan (machine time) | sum over letters | speed-up | per letter (min-max) | list-scheduled | wall time |"
echo "|---|---|---|---|---|---|---|"
first=""
for k in $machines; do
  run=$work/k$k
  mkdir -p "$run"
  q="sqlite:$run/queue.db"
  "$bin" queue add --documents "$work/docs.json" --queue "$q" >/dev/null
  t0=$(date +%s.%N)
  pids=()
  for w in $(seq 1 "$k"); do
    "$bin" worker --vm --vm-speed "$speed" --until-empty --poll 0.2 --name "vm$w" --queue "$q" \
      >"$run/w$w.log" 2>&1 &
    pids+=($!)
  done
  for p in "${pids[@]}"; do
    if ! wait "$p"; then
      echo "fleet_batch: a worker failed at K=$k:" >&2
      echo "fleet_batch: the workers' logs are in $run" >&2
      trap - EXIT
      exit 1
    fi
  done
  t1=$(date +%s.%N)
  # "job 7 (row 7: N6): done in 41.234 s of machine time": per machine its sum, per letter its time.
  read -r n sum min max < <(cat "$run"/w*.log | awk '/ done in / {
      for (i = 1; i <= NF; ++i) if ($i == "in") t = $(i + 1)
      n++; sum += t; if (min == "" || t < min) min = t; if (t > max) max = t }
    END { printf "%d %.3f %.3f %.3f\n", n, sum, min, max }')
  if [ "$n" -ne "$letters" ]; then
    echo "fleet_batch: $n of $letters letters done at K=$k; the workers' logs are in $run" >&2
    trap - EXIT
    exit 1
  fi
  span=0
  for w in $(seq 1 "$k"); do
    s=$(awk '/ done in / { for (i = 1; i <= NF; ++i) if ($i == "in") t += $(i + 1) } END { printf "%.3f", t + 0 }' "$run/w$w.log")
    if (($(echo "$s > $span" | bc))); then span=$s; fi
  done
  if [ -z "$first" ]; then
    first=$span
    # The first run's time of each letter, in job order, for the list scheduling.
    cat "$run"/w*.log | awk '/ done in / { for (i = 1; i <= NF; ++i) if ($i == "in") print $2 + 0, $(i + 1) }' |
      sort -n | awk '{ print $2 }' >"$work/letter_times"
  fi
  listed=$(awk -v k="$k" '{ m = 1; for (i = 2; i <= k; ++i) if (load[i] + 0 < load[m] + 0) m = i; load[m] += $1 }
    END { s = 0; for (i = 1; i <= k; ++i) if (load[i] > s) s = load[i]; printf "%.1f", s }' "$work/letter_times")
  wall=$(echo "$t1 - $t0" | bc)
  printf '| %d | %.1f s | %.1f s | %.2fx | %.2f-%.2f s | %s s | %.1f s |\n' "$k" "$span" "$sum" \
    "$(echo "$first / $span" | bc -l)" "$min" "$max" "$listed" "$wall"
done

#!/usr/bin/env bash
# The --jobs figures of docs/results.md: one hybrid-bench sweep run with --jobs 1
# and with --jobs 2, alternating, REPS times each; per run, its time_all under
# each (median over the repetitions), and the sweep's wall time.
#   docs/measure-jobs.sh BUILD_DIR OUT_DIR [REPS]   (default 3; 0: tabulate OUT_DIR's runs again)
set -euo pipefail
build=${1:?usage: measure-jobs.sh BUILD_DIR OUT_DIR [REPS]}
out=${2:?usage: measure-jobs.sh BUILD_DIR OUT_DIR [REPS]}
reps=${3:-3}
bench=$build/tools/hybrid-bench
instances=$(cd "$(dirname "${BASH_SOURCE[0]}")/../examples/legged/instances" && pwd)
sweep=(--instances "$instances" --domain legged --configs INT,PRE+INT --timeout 10 --memory-limit 4096)

now() { date +%s.%N; }
walls=()
for ((k = 0; k < reps; ++k)); do
  for jobs in 1 2; do
    t0=$(now)
    "$bench" "${sweep[@]}" --jobs "$jobs" --out "$out/jobs$jobs-$k" 2>/dev/null
    walls+=("jobs$jobs $(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')")
  done
done

# run instance config mode status time_all plans, one line per run
table() { grep -oE '"(run|plans|time_all)":[-0-9.e]+|"(instance|config|mode|status)":"[^"]*"' "$1" |
          sed 's/^"[a-z_]*"://; s/"//g' | paste -d' ' - - - - - - -; }
for f in "$out"/jobs*-*/runs.jsonl; do table "$f" >"${f%/runs.jsonl}.txt"; done
echo "| instance | configuration | mode | --jobs 1: time s | --jobs 2: time s | ratio |"
echo "|---|---|---|---:|---:|---:|"
awk '
  FNR == 1 { j = (FILENAME ~ /jobs2-/) ? 2 : 1 }
  { key = $1; name[key] = $2 " | " $3 " | " $4; t[key, j] = t[key, j] " " $6; seen[key]++; if ($5 != "ok") stopped[key]++ }
  function median(s,    a, n, i, k, x) { n = split(s, a, " "); for (i = 2; i <= n; ++i) { x = a[i]; for (k = i - 1; k >= 1 && a[k] > x; --k) a[k + 1] = a[k]; a[k + 1] = x }
                                           return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
  END { for (key = 0; key in name; ++key) { a = median(t[key, 1]); b = median(t[key, 2]); r = a > 0 ? b / a : 0
          note = stopped[key] ? sprintf(" (%d of %d stopped)", stopped[key], seen[key]) : ""
          printf "| %s | %.3f | %.3f | %.2f%s |\n", name[key], a, b, r, note
          if (!stopped[key] && r > 0) { s += log(r); n++ } }
        printf "\ngeometric mean ratio (--jobs 2 / --jobs 1) of the per-run times: %.2f over the %d runs that no limit stopped\n", exp(s / n), n }
' "$out"/jobs*-*.txt
((reps == 0)) || echo "sweep wall times (s): ${walls[*]}; load average $(cut -d' ' -f1-3 /proc/loadavg)"

#!/usr/bin/env bash
# What a diagnosis costs: `why` against one `check`, on every spec of specs/ and every file of
# slugs' corpus that slugs decides (verdicts.tsv, and the compiled `.slugsin` beside each
# generated `.structuredslugs`). Per file: the median wall time of RUNS release runs of each
# (milliseconds, reading and encoding included), their ratio, why's verdict and solves.
# Usage: benches/why_table.sh [TIMEOUT_SECONDS] [FILTER]   (defaults 600, every file)
#   RUNS=3 (runs per measurement), SPECMEND=target/release/specmend (the binary timed).
set -euo pipefail
cd "$(dirname "$0")/.."
limit=${1:-600}
filter=${2:-}
runs=${RUNS:-3}
bin=${SPECMEND:-target/release/specmend}
corpus=${SPECMEND_CORPUS:-../shared/corpus}/slugs
[[ -n ${SPECMEND:-} ]] || cargo build --release --quiet
out=$(mktemp)
trap 'rm -f "$out"' EXIT

files=()
for f in specs/*.toml; do files+=("$f"); done
while IFS=$'\t' read -r file expected _; do
  [[ $expected == unknown ]] && continue
  files+=("$corpus/$file")
  twin="$corpus/${file%.structuredslugs}.slugsin"
  [[ $file == generated/*.structuredslugs && -f $twin ]] && files+=("$twin")
done < <(tail -n +2 "$corpus/verdicts.tsv")

# Sets `ms` to the median milliseconds of `runs` runs of the command and `code` to its exit
# code (the last run's), and leaves its stdout in $out. A timeout stops the runs.
median_ms() {
  local times=() s e
  for ((r = 0; r < runs; r++)); do
    s=$(date +%s%N)
    set +e
    timeout "$limit" "$@" >"$out" 2>/dev/null
    code=$?
    set -e
    e=$(date +%s%N)
    times+=($(((e - s) / 1000000)))
    [[ $code == 124 ]] && break
  done
  ms=$(printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
}

printf '| file | check ms | why ms | why/check | verdict | blame | core | solves |\n'
printf '|---|---:|---:|---:|---|---|---:|---:|\n'
ratios=()
for f in "${files[@]}"; do
  [[ -n $filter && $f != *$filter* ]] && continue
  name=${f#"$corpus"/}
  median_ms "$bin" check "$f"
  check_ms=$ms
  if [[ $code == 124 ]]; then
    printf '| %s | >%s s | | | | | | |\n' "$name" "$limit"
    continue
  fi
  median_ms "$bin" why --json "$f"
  why_ms=$ms
  if [[ $code == 124 ]]; then
    printf '| %s | %s | >%s s | | | | | |\n' "$name" "$check_ms" "$limit"
    continue
  fi
  read -r verdict blame lines solves < <(python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
print(d["verdict"], d.get("blame", "-"), len(d["core"]), d["solves"])' "$out")
  ratio=$(echo "scale=2; $why_ms / ($check_ms + 0.001)" | bc -l)
  ratios+=("$ratio")
  printf '| %s | %s | %s | %.1f | %s | %s | %s | %s |\n' \
    "$name" "$check_ms" "$why_ms" "$ratio" "$verdict" "$blame" "$lines" "$solves"
done
printf '%s\n' "${ratios[@]}" | sort -n | tail -n 1 | xargs printf '\nlargest why/check: %s\n'

#!/usr/bin/env bash
# The closing-note table: for every generated slugs file, slugs' seconds, specmend's median of
# three release runs, and specmend's peak memory (max RSS from /usr/bin/time).
# Usage: benches/corpus_table.sh [TIMEOUT_SECONDS]   (default 200, slugs' own cut-off)
set -euo pipefail
cd "$(dirname "$0")/.."
limit=${1:-200}
cargo build --release --quiet
# The corpus is not part of the project: $SPECMEND_CORPUS names the folder holding slugs/
# (default ../shared/corpus beside the project, as tests/external/mod.rs).
corpus=${SPECMEND_CORPUS:-../shared/corpus}/slugs
printf '| file | expected | slugs s | specmend verdict | specmend median s | peak MiB |\n|---|---|---|---|---|---|\n'
tail -n +2 "$corpus/verdicts.tsv" | grep '^generated/' | while IFS=$'\t' read -r file expected slugs; do
  times=(); verdict=""; peak=0
  for run in 1 2 3; do
    start=$(date +%s.%N)
    set +e
    out=$( { /usr/bin/time -f '%M' timeout "$limit" target/release/specmend check "$corpus/$file" >/dev/null; } 2>&1 )
    code=$?
    set -e
    end=$(date +%s.%N)
    kb=$(echo "$out" | tail -n 1)
    [[ "$kb" =~ ^[0-9]+$ ]] && (( kb > peak )) && peak=$kb
    case $code in 0) verdict=realizable;; 1) verdict=unrealizable;; 124) verdict="timeout";; *) verdict="error($code)";; esac
    times+=("$(echo "$end - $start" | bc)")
    [[ $verdict == timeout ]] && break
  done
  median=$(printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  printf '| %s | %s | %s | %s | %.3f | %.0f |\n' "${file#generated/}" "$expected" "$slugs" "$verdict" "$median" "$(echo "$peak / 1024" | bc -l)"
done

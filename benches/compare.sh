#!/usr/bin/env bash
# Before/after in one run on one machine: builds an earlier commit beside the current tree and
# times both (and, when given, a slugs binary) on the same files, alternating runs so that load
# on the machine falls on both sides alike.
#
# Usage: benches/compare.sh [options]
#   --base REV       the earlier commit (default 4a1281f, before the speed work on the corpus)
#   --filter REGEX   only files whose path matches (grep -E)
#   --timeout S      seconds per run (default 200, slugs' own cut-off in verdicts.tsv)
#   --runs N         runs per file and side; the median is reported (default 3)
#   --extra DIR      also every .slugsin / .structuredslugs file under DIR (no slugs time known)
#   --slugs BIN      a slugs binary to time in the same run (every file gets a measured slugs
#                    time; verdicts.tsv's time is used when absent)
#   --max-slugs S    only corpus files slugs decides within S seconds (verdicts.tsv)
#   --unknown        only corpus files slugs did not decide in its 200 s (verdicts.tsv)
#   --no-corpus      skip the slugs corpus (only --extra files and the factory unicycle)
#   --no-factory     skip the factory unicycle rows
#   --memory-cap G   pass --memory-cap G (GiB) to both sides' check (the unknown files' 8 GiB)
#
# Prints a Markdown table: slugs s, before s, after s, after/before, after/slugs, the peak
# memory of each side (MiB, the largest over its runs; GNU time), the verdicts (a verdict that
# differs between the two sides is marked DIFFERENT), then geometric means.
set -euo pipefail
cd "$(dirname "$0")/.."
base=4a1281f filter=. limit=200 runs=3 extra="" slugs="" corpus=1 factory=1 max_slugs="" unknown=0
cap=()
while (($#)); do
  case $1 in
    --base) base=$2; shift 2;;
    --filter) filter=$2; shift 2;;
    --timeout) limit=$2; shift 2;;
    --runs) runs=$2; shift 2;;
    --extra) extra=$2; shift 2;;
    --slugs) slugs=$2; shift 2;;
    --max-slugs) max_slugs=$2; shift 2;;
    --unknown) unknown=1; shift;;
    --no-corpus) corpus=0; shift;;
    --no-factory) factory=0; shift;;
    --memory-cap) cap=(--memory-cap "$2"); shift 2;;
    *) echo "unknown option $1" >&2; exit 2;;
  esac
done

# The earlier commit, built once per commit in its own worktree and target directory.
rev=$(git rev-parse --short "$base")
scratch=${SPECMEND_COMPARE_DIR:-/tmp/specmend-compare}
mkdir -p "$scratch"
tree="$scratch/tree-$rev"
if [[ ! -x "$tree/target/release/specmend" ]]; then
  rm -rf "$tree"
  git worktree prune
  git worktree add --detach --force "$tree" "$rev" >/dev/null
  (cd "$tree" && cargo build --release --quiet)
fi
before="$tree/target/release/specmend"
cargo build --release --quiet
after=target/release/specmend

# The corpus is not part of the project: $SPECMEND_CORPUS names the folder holding slugs/
# (default ../shared/corpus beside the project, as tests/external/mod.rs).
corpus_dir=${SPECMEND_CORPUS:-../shared/corpus}/slugs
declare -A known
if [[ -f $corpus_dir/verdicts.tsv ]]; then
  while IFS=$'\t' read -r file _ seconds; do known[$corpus_dir/$file]=$seconds; done \
    < <(tail -n +2 "$corpus_dir/verdicts.tsv")
fi

files=()
if ((corpus)) && [[ -f $corpus_dir/verdicts.tsv ]]; then
  while IFS=$'\t' read -r file _ seconds; do
    if ((unknown)); then
      [[ $seconds == \>* ]] || continue
    elif [[ -n $max_slugs ]]; then
      [[ $seconds == \>* ]] && continue
      (($(echo "$seconds > $max_slugs" | bc))) && continue
    fi
    files+=("$corpus_dir/$file")
  done < <(tail -n +2 "$corpus_dir/verdicts.tsv")
fi
if [[ -n $extra ]]; then
  while IFS= read -r f; do files+=("$f"); done \
    < <(find "$extra" -type f \( -name '*.slugsin' -o -name '*.structuredslugs' \) | sort)
fi

# One timed run: prints "SECONDS VERDICT PEAK_KB" (verdict: the exit code's meaning, or
# timeout; peak resident memory from GNU time, 0 without it).
timer=""
[[ -x /usr/bin/time ]] && timer=/usr/bin/time
run() {
  local start end code peak=0 mem
  mem=$(mktemp)
  start=$(date +%s.%N)
  set +e
  if [[ -n $timer ]]; then
    "$timer" -f %M -o "$mem" timeout "$limit" "$@" >/dev/null 2>&1
  else
    timeout "$limit" "$@" >/dev/null 2>&1
  fi
  code=$?
  set -e
  end=$(date +%s.%N)
  [[ -n $timer ]] && peak=$(grep -Eo '^[0-9]+$' "$mem" | tail -1)
  rm -f "$mem"
  local verdict
  case $code in 0) verdict=realizable;; 1) verdict=unrealizable;; 124) verdict=timeout;; *) verdict="error$code";; esac
  echo "$(echo "$end - $start" | bc) $verdict ${peak:-0}"
}

median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

# slugs' exit code does not carry the verdict: read it from its output. slugs reads only
# `.slugsin`; a `.structuredslugs` file is timed through the `.slugsin` beside it (the corpus
# ships both), and prints "unknown" when there is none.
run_slugs() {
  local input=$1
  if [[ $input == *.structuredslugs ]]; then
    input=${input%.structuredslugs}.slugsin
    [[ -f $input ]] || { echo "0 unknown"; return; }
  fi
  local start end out
  start=$(date +%s.%N)
  set +e
  out=$(timeout "$limit" "$slugs" "$input" 2>&1 >/dev/null)
  local code=$?
  set -e
  end=$(date +%s.%N)
  local verdict=unknown
  ((code == 124)) && verdict=timeout
  grep -q 'RESULT: Specification is realizable' <<<"$out" && verdict=realizable
  grep -q 'RESULT: Specification is unrealizable' <<<"$out" && verdict=unrealizable
  echo "$(echo "$end - $start" | bc) $verdict"
}

log_sum_ab=0 n_ab=0 log_sum_as=0 n_as=0
row() { # name, slugs seconds ('' unknown), command args...
  local name=$1 slugs_s=$2; shift 2
  local tb=() ta=() vb="" va="" pb=0 pa=0 s v p
  for ((k = 0; k < runs; k++)); do
    read -r s v p < <(run "$before" "$@"); tb+=("$s"); vb=$v; ((p > pb)) && pb=$p
    read -r s v p < <(run "$after" "$@"); ta+=("$s"); va=$v; ((p > pa)) && pa=$p
    [[ $vb == timeout && $va == timeout ]] && break
    # Long rows are timed once: their ratio does not need a median to be read.
    (($(echo "${tb[0]} > 30 && ${ta[0]} > 30" | bc))) && break
  done
  local mb ma
  mb=$(printf '%s\n' "${tb[@]}" | median)
  ma=$(printf '%s\n' "${ta[@]}" | median)
  local ab="" as=""
  if [[ $vb != timeout && $va != timeout ]]; then
    ab=$(echo "$ma / $mb" | bc -l)
    log_sum_ab=$(echo "$log_sum_ab + l($ab)" | bc -l); n_ab=$((n_ab + 1))
  fi
  if [[ -n $slugs_s && $slugs_s != \>* && $va != timeout ]]; then
    as=$(echo "$ma / $slugs_s" | bc -l)
    log_sum_as=$(echo "$log_sum_as + l($as)" | bc -l); n_as=$((n_as + 1))
  fi
  local verdicts="$vb / $va"
  [[ $vb == "$va" ]] && verdicts=$va
  [[ $vb != "$va" && $vb != timeout && $va != timeout ]] && verdicts="DIFFERENT: $vb / $va"
  printf '| %s | %s | %.3f | %.3f | %s | %s | %d | %d | %s |\n' "$name" "${slugs_s:-?}" "$mb" "$ma" \
    "$( [[ -n $ab ]] && printf '%.2f' "$ab" || echo -)" \
    "$( [[ -n $as ]] && printf '%.2f' "$as" || echo -)" $((pb / 1024)) $((pa / 1024)) "$verdicts"
}

echo "before: $rev ($(git log -1 --format=%cs "$rev")), after: $(git rev-parse --short HEAD)$(git diff --quiet || echo '+changes'), $runs runs each, timeout ${limit}s"
echo
echo '| file | slugs s | before s | after s | after/before | after/slugs | before MiB | after MiB | verdict |'
echo '|---|---|---|---|---|---|---|---|---|'
for f in "${files[@]}"; do
  grep -qE "$filter" <<<"$f" || continue
  slugs_s=${known[$f]:-}
  if [[ -n $slugs ]]; then
    read -r s v < <(run_slugs "$f")
    case $v in
      timeout) slugs_s=">$limit";;
      realizable | unrealizable) slugs_s=$(printf '%.3f' "$s");;
      *) ;; # no verdict from slugs: keep verdicts.tsv's time, if any
    esac
  fi
  row "${f#"$corpus_dir"/}" "$slugs_s" check "${cap[@]}" "$f"
done
if ((factory)); then
  work=$(mktemp -d)
  cp specs/factory_unicycle.toml "$work/task.toml"
  # Without -o, revise writes nothing: every run starts from the same file.
  row "revise --yes factory_unicycle" "" revise --yes "$work/task.toml"
  # The revised spec as the current tree writes it, checked by both sides.
  "$after" revise --yes -o "$work/revised.toml" "$work/task.toml" >/dev/null 2>&1 || true
  [[ -f $work/revised.toml ]] && row "check factory_unicycle revised" "" check "$work/revised.toml"
  rm -rf "$work"
fi
echo
[[ $n_ab -gt 0 ]] && printf 'geometric mean after/before over %d rows: %.3f\n' "$n_ab" "$(echo "e($log_sum_ab / $n_ab)" | bc -l)"
[[ $n_as -gt 0 ]] && printf 'geometric mean after/slugs over %d rows: %.3f\n' "$n_as" "$(echo "e($log_sum_as / $n_as)" | bc -l)"
exit 0

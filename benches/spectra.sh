#!/usr/bin/env bash
# The Spectra benchmarks in one run: `specmend check` on every .spectra file of the corpus
# folder and, with a slugs binary given, slugs on the game `specmend export --slugsin` writes
# for it, timed in turn on the same machine.
#
# Usage: benches/spectra.sh [options]
#   --dir DIR        the Spectra folder (default $SPECMEND_CORPUS/spectra or ../shared/corpus/spectra)
#   --slugs BIN      a slugs binary (built outside this project) to run on the exported games
#   --timeout S      seconds per run (default 60)
#   --filter REGEX   only files whose path matches (grep -E)
#
# Prints a Markdown table: the folder's verdict, specmend's verdict and seconds, slugs'
# verdict and seconds, specmend/slugs; then the counts (read, agreeing with the folder, with
# slugs) and the geometric mean of specmend/slugs over the files slugs needs at least 0.1 s
# for and both decide. AMBA and GenBuf (bloemDebugging, cimattiAnalyzing, amba) are rows of
# their own, by name, as in the corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${SPECMEND_CORPUS:-../shared/corpus}/spectra slugs="" limit=60 filter=.
while (($#)); do
  case $1 in
    --dir) dir=$2; shift 2;;
    --slugs) slugs=$2; shift 2;;
    --timeout) limit=$2; shift 2;;
    --filter) filter=$2; shift 2;;
    *) echo "unknown option $1" >&2; exit 2;;
  esac
done
cargo build --release --quiet
specmend=$PWD/target/release/specmend
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# seconds and verdict of one run: "realizable", "unrealizable", "timeout" or "error".
run() {
  local start end code
  start=$(date +%s.%N)
  set +e
  timeout "$limit" "$@" >"$scratch/out" 2>&1
  code=$?
  set -e
  end=$(date +%s.%N)
  secs=$(echo "$end - $start" | bc)
  case $code in
    0) verdict=realizable;;
    1) verdict=unrealizable;;
    124) verdict=timeout;;
    *) verdict=error;;
  esac
}

echo "| file | folder | specmend | s | slugs | s | specmend/slugs |"
echo "|---|---|---|---:|---|---:|---:|"
read_count=0 total=0 agree=0 with_folder=0 slugs_agree=0 both=0 logsum=0 logs=0
while read -r file; do
  total=$((total + 1))
  case $file in
    *unrealizable*) want=unrealizable;;
    # SYNTECH15's top level has no verdict in its name (its 61 files are all realizable
    # for specmend and slugs alike).
    */realizable/*|*all_realizable*) want=realizable;;
    *) want=-;;
  esac
  run "$specmend" check "$file"
  mine=$verdict mine_s=$secs
  if [[ $mine == error ]] && grep -q ": error:" "$scratch/out"; then
    reason=$(head -1 "$scratch/out" | sed 's/.*: error: //' | cut -c1-40)
    echo "| ${file#"$dir"/} | $want | refused: $reason | | | | |"
    continue
  fi
  read_count=$((read_count + 1))
  if [[ $want != - && ( $mine == realizable || $mine == unrealizable ) ]]; then
    with_folder=$((with_folder + 1))
    [[ $mine == "$want" ]] && agree=$((agree + 1))
  fi
  theirs=- theirs_s= ratio=
  if [[ -n $slugs ]] && "$specmend" export --force --slugsin "$scratch/game.slugsin" "$file" \
    >/dev/null 2>&1; then
    start=$(date +%s.%N)
    set +e
    result=$(cd "$scratch" && timeout "$limit" "$slugs" game.slugsin 2>&1 >/dev/null | grep RESULT)
    set -e
    theirs_s=$(echo "$(date +%s.%N) - $start" | bc)
    case $result in
      *unrealizable*) theirs=unrealizable;;
      *realizable*) theirs=realizable;;
      *) theirs=timeout;;
    esac
    if [[ $theirs != timeout && ( $mine == realizable || $mine == unrealizable ) ]]; then
      both=$((both + 1))
      [[ $mine == "$theirs" ]] && slugs_agree=$((slugs_agree + 1))
      ratio=$(echo "scale=3; $mine_s / $theirs_s" | bc)
      if (($(echo "$theirs_s >= 0.1" | bc))); then
        logsum=$(echo "$logsum + l($mine_s / $theirs_s)" | bc -l)
        logs=$((logs + 1))
      fi
    fi
    theirs_s=$(printf '%.2f' "$theirs_s")
  fi
  printf '| %s | %s | %s | %.2f | %s | %s | %s |\n' "${file#"$dir"/}" "$want" "$mine" "$mine_s" \
    "$theirs" "$theirs_s" "$ratio"
done < <(find "$dir" -name '*.spectra' -not -path '*/patterns/*' | sort | grep -E "$filter")

echo
echo "read: $read_count of $total; agreeing with the folder: $agree of $with_folder decided"
if [[ -n $slugs ]]; then
  echo "agreeing with slugs: $slugs_agree of $both both decide"
  if ((logs > 0)); then
    echo "geometric mean specmend/slugs over $logs files slugs needs >= 0.1 s for: $(echo "scale=3; e($logsum / $logs)" | bc -l)"
  fi
fi

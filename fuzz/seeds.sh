#!/usr/bin/env bash
# Gathers the seed corpora of the fuzz targets into fuzz/corpus/<target>/ (gitignored): the
# tasks of specs/, benches/ and the starter, the TOML tasks written inline in tests/*.rs and
# in the Markdown docs, the shipped themes, the hand-written scripts of fuzz/seeds/, and the
# external corpus ($SPECMEND_CORPUS, default ../shared/corpus: slugs' files and the paper
# authors' inputs). DDDMP seeds are the paper's `.bdd` files and, when a specmend binary is
# at hand ($SPECMEND_BIN, else target/release/specmend, else target/debug/specmend), `export --paper-code` of the grid
# tasks of specs/. Seeds are named by their content's hash, so gathering twice adds nothing.
#
# Usage: fuzz/seeds.sh            (from anywhere; prints how many seeds each target got)
set -euo pipefail
cd "$(dirname "$0")/.."
corpus_root=${SPECMEND_CORPUS:-../shared/corpus}
bins=("${SPECMEND_BIN:-target/release/specmend}" target/debug/specmend)
out=fuzz/corpus
targets=(toml_task structuredslugs slugsin dddmp theme sim_inputs pipeline formula_graph ui_keys)
for t in "${targets[@]}"; do mkdir -p "$out/$t"; done

# add TARGET [PREFIX] < content: one seed, named by its hash (PREFIX: the pipeline's format
# byte, written before the content).
add() {
  local tmp
  tmp=$(mktemp)
  { [[ -n ${2:-} ]] && printf '%s' "$2"; cat; } > "$tmp"
  mv "$tmp" "$out/$1/$(sha1sum < "$tmp" | cut -c1-40)"
}
# add_file TARGET FILE [PIPELINE_PREFIX]: FILE as a seed of TARGET and, when at most 4 KiB
# and a prefix is given, of the pipeline.
add_file() {
  add "$1" < "$2"
  if [[ -n ${3:-} ]] && (($(stat -c %s "$2") <= 4096)); then add pipeline "$3" < "$2"; fi
}

# TOML tasks in the repository.
for f in specs/*.toml benches/*.toml src/cli/starter.toml; do
  [[ -f $f ]] && add_file toml_task "$f" T
done
# TOML tasks written inline: raw strings of tests/*.rs and ```toml blocks of the docs that
# have a [workspace] table.
tmpdir=$(mktemp -d)
trap 'rm -rf "$tmpdir"' EXIT
OUT="$tmpdir" perl -0777 -ne '
  while (/r(#+)"(.*?)"\1/gs) { my $s = $2; next unless $s =~ /\[workspace\]/;
    open(my $o, ">", sprintf("%s/test-%d.toml", $ENV{OUT}, ++$n)) or die; print $o $s; close $o; }
  while (/```toml\n(.*?)```/gs) { my $s = $1; next unless $s =~ /\[workspace\]/;
    open(my $o, ">", sprintf("%s/doc-%d.toml", $ENV{OUT}, ++$n)) or die; print $o $s; close $o; }
' tests/*.rs README.md docs/*.md 2>/dev/null || true
# (perl's -n with several files keeps $n across them, so every file gets its own name.)
for f in "$tmpdir"/*.toml; do [[ -f $f ]] && add_file toml_task "$f" T; done

# Themes.
for f in themes/*.toml; do add_file theme "$f"; done
# Hand-written seeds (targets without files elsewhere).
for d in fuzz/seeds/*/; do
  t=$(basename "$d")
  for f in "$d"*; do [[ -f $f ]] && add_file "$t" "$f"; done
done

# The external corpus.
if [[ -d $corpus_root ]]; then
  while IFS= read -r -d '' f; do
    case $f in
      *.structuredslugs | *.structureslugs) add_file structuredslugs "$f" S ;;
      *.slugsin) add_file slugsin "$f" P ;;
      */examples/*.txt) add_file slugsin "$f" P ;;
      *.bdd | *.dddmp | *.add) add_file dddmp "$f" ;;
      *.toml) add_file toml_task "$f" T ;;
    esac
  done < <(find "$corpus_root" -type f -size -65k -print0)
else
  echo "fuzz/seeds.sh: no external corpus at $corpus_root (set SPECMEND_CORPUS); in-repo seeds only" >&2
fi

# DDDMP written by specmend itself: the grid tasks of specs/ exported for the paper's fork.
exported=0
for bin in "${bins[@]}"; do
  [[ -x $bin ]] || continue
  for f in specs/*grid*.toml specs/paper_example1.toml; do
    d="$tmpdir/export-$(basename "$f" .toml)"
    rm -rf "$d"
    timeout 60 "$bin" export --paper-code "$d" "$f" > /dev/null 2>&1 || continue
    exported=1
    for g in "$d"/*.bdd; do [[ -f $g ]] && add_file dddmp "$g"; done
    for g in "$d"/*.slugsin; do [[ -f $g ]] && add_file slugsin "$g" P; done
  done
  ((exported)) && break
done
((exported)) || echo "fuzz/seeds.sh: no specmend binary with \`export --paper-code\` (set SPECMEND_BIN); no exported DDDMP seeds" >&2

# formula_graph: doubling chains (`& ? k ? k`, each entry twice the tree of the one before) in
# each section, and a chain of alternating `|` and `!`.
for section in 0 1 2; do
  python3 - "$section" <<'PY' | add formula_graph
import sys
section = int(sys.argv[1])
out = bytes([section, 0])
for k in range(60):
    out += bytes([2 if k % 2 else 3, k, k])
sys.stdout.buffer.write(out)
PY
done
printf '\x00\x04\x01\x00\x03\x00\x01\x01\x02\x02\x01\x03' | add formula_graph
# ui_keys: an 80×24 frame, then walks through the revisions, accepting, rejecting, undoing,
# cancelling and editing the file between keys.
printf '\x3c\x13\x01\x08\x09\x0a\x0b\x12\x13\x00\x04\xc1\x13\xc2\x06' | add ui_keys
printf '\x00\x00\x11\x11\x10\x14\x14\x05\x0e\x0f\x0f\xe5\xea\x07\x06' | add ui_keys
printf '\xc8\x2a\x08\x08\x08\x09\x0a\xc0\x08\x13\x13\x13\x12\x12' | add ui_keys

for t in "${targets[@]}"; do
  printf '%-16s %5d seeds\n' "$t" "$(find "$out/$t" -type f | wc -l)"
done

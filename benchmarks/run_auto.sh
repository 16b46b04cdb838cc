#!/usr/bin/env bash
# The benchmark behind the `auto` solver's rules (solvers/src/auto_choice.cpp):
# every scenario in 2-D, 3-D and 4-D at two sizes each (4-D: three, 48^4 the
# size where lsm overtakes fim), 1 and 2 threads, every solver and `auto`, in
# one run (about 45 min on 2 cores), then the derivation:
#   benchmarks/run_auto.sh [OUT_DIR=benchmarks/results]
# writes OUT_DIR/auto.jsonl and OUT_DIR/auto_rules.md (thresholds, and auto
# against the fastest solver of each row). fmm-binary is left out: it orders
# cells as fmm does and is never faster by more than noise (NOTES.md).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-benchmarks/results}
mkdir -p "$out"
E=./build/apps/eikon
S=auto,fmm,ufmm,pufmm,fsm,lsm,fim
rows="$out/auto.jsonl"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
$E bench --scenario empty,checker,checker100,random,sine,barriers,maze,multi --dims 2 --sizes 512,2048 \
  --solvers $S --threads 1,2 --reps 3 --out "$tmp/d2.jsonl"
for d in 3 4; do
  sizes=$([ $d = 3 ] && echo 64,128 || echo 16,32,48)
  $E bench --scenario empty,checker,checker100,random,sine,barriers,multi --dims $d --sizes $sizes \
    --solvers $S --threads 1,2 --reps 3 --out "$tmp/d$d.jsonl"
done
# Riemannian problems: the solvers that take a metric (fim on a spiral is slow: small sizes).
$E bench --scenario aniso-const,aniso-spiral --dims 2 --sizes 512 --solvers auto,fmm,fim --threads 1,2 --reps 1 --out "$tmp/a2.jsonl"
$E bench --scenario aniso-const,aniso-spiral --dims 3 --sizes 64 --solvers auto,fmm,fim --threads 1,2 --reps 1 --out "$tmp/a3.jsonl"
$E bench --scenario aniso-const,aniso-spiral --dims 4 --sizes 16 --solvers auto,fmm,fim --threads 1,2 --reps 1 --out "$tmp/a4.jsonl"
cat "$tmp"/d2.jsonl "$tmp"/d3.jsonl "$tmp"/d4.jsonl "$tmp"/a2.jsonl "$tmp"/a3.jsonl "$tmp"/a4.jsonl > "$rows.part"
mv "$rows.part" "$rows"
# The committed rules were fitted to this run and two more of 4-D alone, where
# fim's two-thread speed changes from run to run (each file counts as a run):
#   derive_auto_rules.py auto.jsonl auto_4d_r2.jsonl auto_4d_r3.jsonl
extra=()
for f in "$out"/auto_4d_r*.jsonl; do [ -e "$f" ] && extra+=("$f"); done
/usr/bin/python3 benchmarks/derive_auto_rules.py "$rows" "${extra[@]}" --markdown "$out/auto_rules.md" || true

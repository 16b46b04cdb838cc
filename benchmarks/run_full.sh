#!/usr/bin/env bash
# The full benchmark run behind the README's figures and table (about 20 min on
# 2 cores). Heavy sizes are opt-in: CI runs only the smoke case.
#   benchmarks/run_full.sh [OUT_DIR=benchmarks/results]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-benchmarks/results}
mkdir -p "$out"
E=./build/apps/eikon
S=fmm,ufmm,pufmm,fsm,lsm,fim
rows="$out/full.jsonl"
: > "$rows"
# 2-D: the cheap scenarios with 3 reps up to 4096^2, the hard ones (where
# sweepers need hundreds of sweeps) with 1 rep up to 2048^2.
$E bench --scenario empty,sine --dims 2 --sizes 256,512,1024,2048,4096 --solvers $S --threads 1,2 --reps 3 >> "$rows"
$E bench --scenario checker,checker100,random,barriers,maze,multi --dims 2 --sizes 256,512,1024,2048 --solvers $S \
  --threads 1,2 --reps 1 >> "$rows"
# 3-D and 4-D, 1 rep at the largest sizes.
$E bench --scenario empty,sine --dims 3 --sizes 64,128 --solvers $S --threads 1,2 --reps 3 >> "$rows"
$E bench --scenario empty,random,barriers --dims 3 --sizes 256 --solvers $S --threads 1,2 --reps 1 >> "$rows"
$E bench --scenario empty,sine --dims 4 --sizes 16,32 --solvers $S --threads 1,2 --reps 3 >> "$rows"
$E bench --scenario empty,random --dims 4 --sizes 48 --solvers $S --threads 1,2 --reps 1 >> "$rows"
# The peer, where Debian's python3-scikit-fmm is installed.
if /usr/bin/python3 -c "import skfmm" 2>/dev/null; then
  P=benchmarks/peers/skfmm_bench.py
  /usr/bin/python3 $P --scenario empty,sine --dims 2 --sizes 256,512,1024,2048,4096 --reps 3 >> "$rows"
  /usr/bin/python3 $P --scenario empty,sine --dims 3 --sizes 64,128 --reps 3 >> "$rows"
  /usr/bin/python3 $P --scenario empty --dims 3 --sizes 256 --reps 1 >> "$rows"
  /usr/bin/python3 $P --scenario empty,sine --dims 4 --sizes 16,32 --reps 3 >> "$rows"
  /usr/bin/python3 $P --scenario empty --dims 4 --sizes 48 --reps 1 >> "$rows"
fi
/usr/bin/python3 benchmarks/plot.py "$rows" --out "$out/figures"

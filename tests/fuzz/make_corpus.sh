#!/usr/bin/env bash
# Regenerates the seed corpora in tests/fuzz/corpus/<target>/ from nothing
# but the project itself (no LASA or SEDS data). Seeds stay small (a few KB)
# so that libFuzzer's mutations stay quick.
#   tests/fuzz/make_corpus.sh            needs build/apps/eikon (scripts/test builds it)
#   EIKON=path/to/eikon tests/fuzz/make_corpus.sh
# Inputs that once crashed a target (crash-*, named after the bug) are kept:
# only the generated seeds are rewritten.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
corpus=tests/fuzz/corpus
eikon=${EIKON:-build/apps/eikon}
[ -x "$eikon" ] || { echo "make_corpus.sh: no eikon binary at $eikon (build it or set EIKON)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for t in npy demos_csv demos_mat png model speed_spec metric_spec numbers param_set; do
  mkdir -p "$corpus/$t"
  find "$corpus/$t" -maxdepth 1 -type f -name 'seed-*' -delete
done

# --- .npy: float64/float32, both orders, and the headers readNpy rejects ----
python3 - "$corpus/npy" <<'PY'
import struct, sys
out = sys.argv[1]
def npy(name, descr, shape, values, fortran=False, version=1, fmt=None):
    shape_txt = "(" + "".join(f"{e}, " if len(shape) == 1 else f"{e}, " for e in shape).rstrip(", ") + ("," if len(shape) == 1 else "") + ")"
    header = "{'descr': '%s', 'fortran_order': %s, 'shape': %s, }" % (descr, "True" if fortran else "False", shape_txt)
    pre = 10 if version == 1 else 12
    header += " " * ((64 - (pre + len(header) + 1) % 64) % 64) + "\n"
    head = b"\x93NUMPY" + bytes([version, 0]) + (struct.pack("<H", len(header)) if version == 1 else struct.pack("<I", len(header)))
    code = fmt or {"<f8": "<d", "<f4": "<f", "<i4": "<i", ">f8": ">d"}[descr]
    body = b"".join(struct.pack(code, v) for v in values)
    open(f"{out}/seed-{name}.npy", "wb").write(head + header.encode() + body)
npy("f8_2x3", "<f8", (2, 3), [0, 1, 2, 3.5, -4, 1e300])
npy("f4_3x2_fortran", "<f4", (3, 2), [1, 2, 3, 4, 5, 6], fortran=True)
npy("f8_1d", "<f8", (4,), [0.25, 0.5, 0.75, 1])
npy("f8_scalar", "<f8", (), [7])
npy("f8_empty", "<f8", (0, 3), [])
npy("f8_3d", "<f8", (2, 2, 2), list(range(8)))
npy("f8_v2", "<f8", (2, 2), [1, 2, 3, 4], version=2)
npy("i4_dtype", "<i4", (2,), [1, 2])
npy("f8_bigendian", ">f8", (2,), [1, 2])
npy("f8_truncated", "<f8", (4, 4), [1, 2, 3])
PY

# --- CSV demonstrations and start points --------------------------------------
head -n 12 tests/data/demos_2d.csv > "$corpus/demos_csv/seed-demos_2d.csv"
head -n 8 tests/data/demos_4d.csv > "$corpus/demos_csv/seed-demos_4d.csv"
cp tests/data/starts_2d.csv "$corpus/demos_csv/seed-starts_2d.csv"
printf 'demo,t,x,y\n0,0,1,2\n0,0.1,1.5,2.5\nb,0,3,4\n0,0.2,2,3\nb,0.5,0,0\n' > "$corpus/demos_csv/seed-interleaved.csv"
printf '\r\n\ndemo, t, x, y, z\r\n0, 0, 1, 2, 3\r\n0, 1, 0, 0, 0\r\n' > "$corpus/demos_csv/seed-crlf_3d.csv"
printf 'demo,t,x,y\n0,1,0,0\n0,0.5,1,1\n' > "$corpus/demos_csv/seed-backwards.csv"
printf 'demo,t,x,y\n0,0,1e308,-1e-308\n0,1,0x1p3,inf\n' > "$corpus/demos_csv/seed-extremes.csv"
printf 'x,y\n1,2\n-3.5,4e1\n,\n' > "$corpus/demos_csv/seed-points.csv"
# The stored SEDS table's layout (readSedsReference), with made-up figures.
printf 'shape,K_mean,rmse_train_mean,rmse_test_mean,edot_train_mean,edot_test_mean,dtwd_train_mean,dtwd_test_mean,repetitions\nCircle,4,2.5,3.25,0.05,0.125,1500,2250.5,10\nLoop,6.5,1e1,0,0,1,3e3,4000,10\n' > "$corpus/demos_csv/seed-seds_table.csv"

# --- .mat: the three layouts readDemonstrationsMat accepts, written with libmatio ------
cc -O1 -o "$tmp/make_mat_seeds" tests/fuzz/make_mat_seeds.c $(pkg-config --cflags --libs matio)
"$tmp/make_mat_seeds" "$corpus/demos_mat"
for f in "$corpus"/demos_mat/*.mat; do
  case $(basename "$f") in seed-*|crash-*) ;; *) mv "$f" "$corpus/demos_mat/seed-$(basename "$f")" ;; esac
done

# --- PNG maps: the repository's map and tiny generated ones -------------------
cp tests/data/map_wall.png "$corpus/png/seed-map_wall.png"
python3 - "$corpus/png" <<'PY'
import struct, sys, zlib
out = sys.argv[1]
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
def png(name, w, h, depth, colour, rows, extra=b"", interlace=0):
    ihdr = struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, interlace)
    raw = b"".join(b"\x00" + r for r in rows)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(f"{out}/seed-{name}.png", "wb").write(data)
png("grey8_4x3", 4, 3, 8, 0, [bytes([0, 64, 128, 255])] * 3)
png("grey1_9x2", 9, 2, 1, 0, [b"\xaa\x80", b"\x55\x00"])
png("rgb8_2x2", 2, 2, 8, 2, [b"\xff\x00\x00\x00\xff\x00", b"\x00\x00\xff\xff\xff\xff"])
png("rgba16_1x1", 1, 1, 16, 6, [b"\x12\x34\x56\x78\x9a\xbc\xde\xf0"])
png("palette2_3x1", 3, 1, 2, 3, [b"\x1b"], extra=chunk(b"PLTE", b"\x00\x00\x00\xff\xff\xff\x80\x80\x80\x10\x20\x30") + chunk(b"tRNS", b"\xff\x80"))
png("grey8_interlaced_5x5", 5, 5, 8, 0, [bytes(range(5))] * 5, interlace=1)
png("greya8_2x1_gamma", 2, 1, 8, 4, [b"\x00\xff\xff\x00"], extra=chunk(b"gAMA", struct.pack(">I", 45455)))
PY

# --- model directories, packed: model.json then "\n@file NAME\n" + bytes ------
# (the format fuzz_model.cpp unpacks)
pack() {  # pack DIR OUT
  local dir=$1 out=$2
  cp "$dir/model.json" "$out"
  for f in "$dir"/*.npy; do
    printf '\n@file %s\n' "$(basename "$f")" >> "$out"
    cat "$f" >> "$out"
  done
}
learn() {  # learn NAME ARGS...
  local name=$1
  shift
  "$eikon" learn --out "$tmp/$name" "$@" > /dev/null
  pack "$tmp/$name" "$corpus/model/seed-$name"
}
learn dense_2d --demos tests/data/demos_2d.csv --grid 12x10 --aoi 2
learn tiled_2d --demos tests/data/demos_2d.csv --grid 12x10 --aoi 2 --tiled
learn obstacles_2d --demos tests/data/demos_2d.csv --grid 12x10 --aoi 2 --box 15,20:25,28
learn exact_authors_2d --demos tests/data/demos_2d.csv --grid 8x6 --aoi 1 --first-wave exact --variant authors
learn periodic_2d --demos tests/data/demos_2d.csv --grid 12x10 --aoi 2 --periodic 0 --period=-40,40
learn anisotropic_2d --demos tests/data/demos_2d.csv --grid 12x10 --aoi 2 --metric anisotropic --anisotropy 5
learn anisotropic_tiled_2d --demos tests/data/demos_2d.csv --grid 12x10 --aoi 2 --metric anisotropic --tiled
learn auto_2d --demos tests/data/demos_2d.csv --grid 12x10 --aoi 2 --auto --auto-candidates 3
learn dense_4d --demos tests/data/demos_4d.csv --grid 3x3x3x3 --aoi 1
learn tiled_4d --demos tests/data/demos_4d.csv --grid 3x3x3x3 --aoi 1 --tiled
# a 3-D model: the 2-D demonstrations lifted onto a plane
awk -F, 'NR == 1 { print $0 ",z"; next } { print $0 "," 0.5 * $3 }' tests/data/demos_2d.csv > "$tmp/demos_3d.csv"
learn dense_3d --demos "$tmp/demos_3d.csv" --grid 5x4x3 --aoi 1

# --- --speed specs: a grid byte, the spec, a newline, then an .npy's bytes ----
seed() { printf '%b' "$2" > "$corpus/$1/seed-$3"; }
seed speed_spec '\x00uniform' uniform
seed speed_spec '\x03uniform:2.5' uniform_value
seed speed_spec '\x01checker:2:0.5:1' checker_3d
seed speed_spec '\x02random:0.1:1:42' random_4d
seed speed_spec '\x00sine' sine
seed speed_spec '\x06walls:2' walls
seed speed_spec '\x09maze:2:7' maze
seed speed_spec '\x04maze:1:3' maze_3d_rejected
seed speed_spec '\x00walls:-1' walls_negative
# the 2-D grid of grid byte 0 is 1x6: a float64 (1, 6) array
python3 - "$corpus/speed_spec/seed-file_2d" <<'PY'
import struct, sys
header = "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 6), }"
header += " " * ((64 - (10 + len(header) + 1) % 64) % 64) + "\n"
body = b"".join(struct.pack("<d", v) for v in [1, 0.5, 0, 2, 1, 1])
open(sys.argv[1], "wb").write(b"\x00F.npy\n" + b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + body)
PY

# --- --metric specs: the same framing as --speed's ------------------------------
seed metric_spec '\x00const:10:30' const_angle
seed metric_spec '\x01const:100:1,1,1' const_vector_3d
seed metric_spec '\x02const:1:0,0,0,1' const_vector_4d
seed metric_spec '\x00const:0.5:30' const_ratio_below
seed metric_spec '\x00const:10:0,0' const_zero_vector
seed metric_spec '\x03spiral:10' spiral
seed metric_spec '\x04spiral:1e4' spiral_3d_largest
# the 2-D grid of grid byte 0 is 1x6: a float64 (1, 6, 3) array, the last cell not positive definite
python3 - "$corpus/metric_spec/seed-file_2d" <<'PY'
import struct, sys
header = "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 6, 3), }"
header += " " * ((64 - (10 + len(header) + 1) % 64) % 64) + "\n"
body = b"".join(struct.pack("<d", v) for v in [1, 0, 1] * 5 + [1, 2, 1])
open(sys.argv[1], "wb").write(b"\x00M.npy\n" + b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + body)
PY

# --- numbers: a selector byte (parser in bits 2.., dimensions in 0-1), text ---
seed numbers '\x00-9223372036854775808' int_min
seed numbers '\x0012x' int_trailing
seed numbers '\x041e-320' double_subnormal
seed numbers '\x04nan' double_nan
seed numbers '\x081001x1001' shape
seed numbers '\x0816x16x16x16' shape_4d
seed numbers '\x080x3' shape_zero
seed numbers '\x0d3,4,5' cell_3d
seed numbers '\x0c-1,2' cell_negative
seed numbers '\x100.5' spacing
seed numbers '\x111,2,0.25,4' spacing_4d
seed numbers '\x140,1' periodic
seed numbers '\x17all' periodic_all
seed numbers '\x160,0,5' periodic_repeated
seed numbers '\x18 1.5, -2e3' point
seed numbers '\x18,' point_empty_fields

# --- ParamSet strings (--param key=value lists) --------------------------------
seed param_set 'order=2,buckets=4096' two
seed param_set ' order = 1 ,tolerance=1e-9, name=x' spaced
seed param_set 'order' no_equals
seed param_set '=3' empty_key
seed param_set 'order=two,width=1.5,big=1e400,,' bad_values
seed param_set 'buckets=-9223372036854775809' int_overflow
seed param_set 'order=1,order=2' repeated

echo "make_corpus.sh: $(find "$corpus" -type f | wc -l) files, $(du -sh "$corpus" | cut -f1) in $corpus"

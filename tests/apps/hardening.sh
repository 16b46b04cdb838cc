#!/usr/bin/env bash
# Faults and hostile inputs against the eikon command line, one case per call:
#   hardening.sh EIKON DATA_DIR WORK_DIR CASE
# Each case sets up its own folder under WORK_DIR, runs eikon, and checks the
# promises of the README's "Guarantees": one clean error line and exit 2 for bad
# input, outputs all or nothing, nothing the command did not create deleted or
# replaced, interrupts cleaned up with exit 128 + signal.
set -uo pipefail
eikon=$1 data=$2 work=$3/hardening-$4 case=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
demos=$data/demos_2d.csv

fail() { echo "FAIL [$case]: $*"; exit 1; }
# run CODE REGEX ARGS...: eikon must exit CODE with one stderr line matching REGEX (CODE 2).
run() {
  local want=$1 regex=$2; shift 2
  "$eikon" "$@" >out.txt 2>err.txt
  local code=$?
  [ "$code" -eq "$want" ] || fail "exit $code, expected $want: eikon $* :: $(cat err.txt)"
  if [ "$want" -eq 2 ]; then
    [ "$(wc -l <err.txt)" -eq 1 ] || fail "stderr is not one line: $(cat err.txt)"
    grep -Eq "^eikon: error: .*$regex" err.txt || fail "stderr does not match '$regex': $(cat err.txt)"
    [ ! -s out.txt ] || fail "a failing command printed to stdout"
  fi
}
# No staged sibling may be left behind in DIR.
no_leftovers() { ! ls -a "${1:-.}" | grep -q '\.eikon' || fail "staged files left in ${1:-.}: $(ls -a "${1:-.}")"; }
# A 1-D float64 .npy of VALUES (comma-separated), with the standard library only.
write_npy() {
  python3 - "$1" "$2" <<'PY'
import struct, sys
values = [float(v) for v in sys.argv[2].split(",")]
header = "{'descr': '<f8', 'fortran_order': False, 'shape': (%d,), }" % len(values)
header += " " * ((64 - (10 + len(header) + 1) % 64) % 64) + "\n"
with open(sys.argv[1], "wb") as f:
    f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + struct.pack("<%dd" % len(values), *values))
PY
}
# model.json of DIR with KEY set to the JSON text VALUE.
set_json() {
  python3 - "$1/model.json" "$2" "$3" <<'PY'
import json, sys
path, key, value = sys.argv[1:]
j = json.load(open(path))
j[key] = json.loads(value)
json.dump(j, open(path, "w"))
PY
}
learn_small() { "$eikon" learn --demos "$demos" --grid 40x30 --aoi 4 "$@" >/dev/null 2>learn.err || fail "learn: $(cat learn.err)"; }

case $case in
  rename-failure-keeps-earlier-outputs)
    # The picture's target is a directory: refused, and keep.npy not replaced.
    echo original >keep.npy
    mkdir picture.png
    run 2 "picture.png' is a directory" solve --grid 20x20 --source 1,1 --out keep.npy --png picture.png
    [ "$(cat keep.npy)" = original ] || fail "keep.npy was replaced"
    no_leftovers ;;
  full-disk-leaves-the-old-model)
    learn_small --out m
    cp m/model.json before.json
    # Writes beyond 64 KiB fail (EFBIG; SIGXFSZ ignored so the write returns the error).
    (trap '' XFSZ; ulimit -f 64; exec "$eikon" learn --demos "$demos" --grid 120x100 --aoi 4 --out m) >out.txt 2>err.txt
    code=$?
    [ $code -eq 2 ] || fail "learn on a full disk exited $code: $(cat err.txt)"
    grep -q "^eikon: error: cannot write" err.txt || fail "unexpected message: $(cat err.txt)"
    cmp -s before.json m/model.json || fail "the old model was changed"
    "$eikon" reproduce --model m --from 20,20 >/dev/null || fail "the old model no longer reproduces"
    no_leftovers ;;
  full-disk-reproduce-writes-nothing)
    learn_small --out m
    (trap '' XFSZ; ulimit -f 1; exec "$eikon" reproduce --model m --from 20,20 --dt 0.0005 --out p.csv) >out.txt 2>err.txt
    code=$?
    [ $code -eq 2 ] || fail "reproduce on a full disk exited $code: $(cat err.txt)"
    [ ! -e p.csv ] || fail "p.csv was written"
    no_leftovers ;;
  interrupt-removes-staged-outputs)
    for sig in INT TERM; do
      EIKON_TEST_STALL_BEFORE_COMMIT=30 "$eikon" learn --demos "$demos" --grid 40x30 --aoi 4 --out "m$sig" \
        >/dev/null 2>&1 &
      pid=$!
      for _ in $(seq 100); do ls -a | grep -q "^\.m$sig\.eikon" && break; sleep 0.1; done
      ls -a | grep -q "^\.m$sig\.eikon" || fail "nothing was staged for m$sig"
      sleep 0.5
      kill -$sig $pid
      wait $pid
      code=$?
      want=$([ $sig = INT ] && echo 130 || echo 143)
      [ $code -eq $want ] || fail "SIG$sig: exit $code, expected $want"
      [ ! -e "m$sig" ] || fail "m$sig appeared"
      no_leftovers
    done ;;
  no-foreign-file-replaced)
    ln -s target.npy link.npy
    run 2 "link.npy' is a symbolic link" solve --grid 8x8 --source 1,1 --out link.npy
    [ -L link.npy ] || fail "the link was replaced"
    run 2 "is a character device" solve --grid 8x8 --source 1,1 --out /dev/null
    mkdir t.npy.partial  # a user's folder with the old staging name
    run 0 "" solve --grid 8x8 --source 1,1 --out t.npy
    [ -d t.npy.partial ] || fail "the user's t.npy.partial was deleted"
    mkdir notes && echo mine >notes/notes.txt
    run 2 "is not empty and is not an eikon model" learn --demos "$demos" --grid 40x30 --aoi 4 --out notes
    [ "$(cat notes/notes.txt)" = mine ] || fail "notes.txt was touched"
    no_leftovers ;;
  relearn-keeps-user-files)
    learn_small --out m
    echo mine >m/paths.csv
    learn_small --out m --sat 0.2
    [ "$(cat m/paths.csv)" = mine ] || fail "the user's paths.csv was not kept"
    grep -q '"sat": 0.2' m/model.json || fail "the model was not replaced"
    no_leftovers ;;
  inputs-must-be-regular-files)
    mkfifo fifo.csv
    timeout 20 "$eikon" learn --demos fifo.csv --out m >out.txt 2>err.txt
    [ $? -eq 2 ] || fail "a FIFO as --demos did not fail at once: $(cat err.txt)"
    grep -q "it is a FIFO, not a regular file" err.txt || fail "$(cat err.txt)"
    run 2 "/dev/zero .demonstrations.: it is a character device" learn --demos /dev/zero --out m
    run 2 "speed.npy.*it is a directory" solve --grid 8x8 --source 1,1 --speed "$(mkdir -p d/speed.npy && echo d/speed.npy)"
    [ ! -e m ] || fail "m was created" ;;
  corrupted-model-is-refused)
    learn_small --out good
    check_field() {  # KEY VALUE REGEX
      rm -rf m && cp -r good m && set_json m "$1" "$2"
      run 2 "$3" reproduce --model m --from 20,20
    }
    check_field grid '[40.7, 30]' "m/model.json field 'grid' must hold integers, not 40.7"
    check_field solver '"nope"' "m/model.json field 'solver'.*unknown solver 'nope'"
    check_field solver_params '"bogus=1"' "has no parameter 'bogus'"
    check_field sat '"x"' "m/model.json field 'sat' must be a number, not \"x\""
    check_field sat 1.5 "m/model.json field 'sat' is 1.5; it must lie in .1e-06, 1."
    check_field variant '"mine"' "field 'variant' is 'mine'; it must be one of paper, authors"
    check_field spacing '[1e300, 1]' "field 'spacing' is 1e.300; it must lie in"
    # learn's default metric is anisotropic: a version-2 model
    check_field version 1 "field 'version' is 1, but the model is anisotropic"
    check_field anisotropy 0.5 "field 'anisotropy' is 0.5; it must lie in"
    rm -rf m && cp -r good m && write_npy m/F.npy 1
    run 2 "m/F.npy: its shape does not match the model's grid 40x30" reproduce --model m --from 20,20 ;;
  corrupted-tiled-model-is-refused)
    learn_small --out good --tiled
    rm -rf m && cp -r good m
    tiles=$(python3 -c "import struct,sys; d=open('m/F.tile_index.npy','rb').read(); print(len(d))")
    [ -n "$tiles" ] || fail "no tile index"
    count=$(python3 - <<'PY'
import ast
d = open('m/F.tile_index.npy', 'rb').read()
n = int.from_bytes(d[8:10], 'little')
print(ast.literal_eval(d[10:10 + n].decode())['shape'][0])
PY
)
    [ "$count" -ge 2 ] || fail "the tiled model has $count tiles; the case needs two"
    write_npy m/F.tile_index.npy "$(python3 -c "print(','.join(['0'] * $count))")"
    run 2 "m/F.tile_index.npy: tile 0 is listed twice" reproduce --model m --from 20,20 ;;
  unbounded-work-is-refused)
    learn_small --out m
    run 2 "dt 1e-09 gives .* samples .*at most 1000000" reproduce --model m --from 20,20 --dt 1e-9
    run 2 "--threads is 500; it must lie in .0, 256." solve --grid 8x8 --source 1,1 --threads 500
    run 2 "--starts is 100000000; it must lie in .1, 10000." arm --grid 8 --starts 100000000
    run 2 "--demos is 1000000; it must lie in .1, 100." arm --grid 8 --demos 1000000
    run 2 "55000x55000 grid with fmm .* needs .* but only .* is available" solve --grid 55000x55000 --source 1,1 ;;
  values-are-not-ignored)
    run 2 "--cell-size is 0; it must lie in" learn --demos "$demos" --cell-size 0 --out m
    run 2 "--cell-size is nan" learn --demos "$demos" --cell-size nan --out m
    run 2 "--margin is -5; it must lie in .0, 1e.100." learn --demos "$demos" --margin -5 --out m
    run 2 "--obstacle-distance is -1; it must lie in" learn --demos "$demos" --grid 40x30 --aoi 4 --ball 5,5:1 \
      --obstacle-distance -1 --out m
    run 2 "--out: an empty name is not a file" solve --grid 8x8 --source 1,1 --out ''
    run 2 "--shapes ',' has an empty name" lasa --data "$data" --shapes , --out l
    learn_small --out model
    run 2 "--obstacle-distance is -1" reproduce --model model --from 20,20 --ball 5,5:1 --obstacle-distance -1
    [ ! -e m ] && [ ! -e l ] || fail "a failing command left its output" ;;
  extreme-values-are-refused)
    run 2 "speed at cell .0, 0. is 1e.200; supported speeds are 0 .an obstacle. and .1e-50, 1e.50." \
      solve --solver fmm-binary --grid 3x3 --source 1,1 --speed uniform:1e200
    run 2 "grid spacing along axis 0 is 1e.155; it must lie in .1e-50, 1e.50." solve --grid 9x9 --source 4,4 --spacing 1e155
    run 2 "cannot number the buckets" solve --solver ufmm --grid 9x9 --source 4,4 --speed checker:1:1e-10:1e10
    run 2 "cannot number the buckets" solve --solver pufmm --grid 9x9 --source 4,4 --speed checker:1:1e-10:1e10
    run 2 "--sat is 1e-300; it must lie in .1e-06, 1." learn --demos "$demos" --sat 1e-300 --out m
    printf 'demo,t,x,y\n0,0,0,0\n0,1,4e300,1\n' >huge.csv
    run 2 "coordinate 0 is 4e.300; it must lie in .-1e.100, 1e.100." learn --demos huge.csv --out m
    run 2 "grid spacing along axis 0 is 1e.160" plan --map "$data/map_wall.png" --start 5,5 --goal 55,35 --cell-size 1e160
    [ ! -e m ] || fail "m was created" ;;
  progress-only-on-a-terminal)
    # Piped stderr (as in CI, logs): no progress line, nothing but errors.
    "$eikon" learn --demos "$demos" --out m1 >out.txt 2>err.txt || fail "learn failed: $(cat err.txt)"
    [ ! -s err.txt ] || fail "progress on a pipe: $(cat err.txt)"
    # A terminal (script(1) gives the command a pseudo-terminal): the stage is shown ...
    script -qec "'$eikon' learn --demos '$demos' --out m2 >/dev/null" /dev/null >tty.txt || fail "learn on a tty failed"
    grep -q "learning on the" tty.txt || fail "no progress on a terminal: $(cat -v tty.txt)"
    # ... but not with --json, whose reader wants stdout alone.
    script -qec "'$eikon' learn --demos '$demos' --out m3 --json >/dev/null" /dev/null >tty.txt || fail "learn --json failed"
    ! grep -q "learning on the" tty.txt || fail "progress with --json: $(cat -v tty.txt)" ;;
  *) echo "unknown case $case" >&2; exit 2 ;;
esac
echo "ok [$case]"

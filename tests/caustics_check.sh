#!/usr/bin/env bash
# The caustics lab from the outside: --sweep writes its table and plot with both methods'
# series, bad parameters exit 2 naming the parameter and leave no image, the flat-water case
# is uniform in the file the grader reads.
# Usage: caustics_check.sh CHECK SOLUTION_BINARY
set -uo pipefail
check=$1 lab=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $check: $*" >&2; exit 1; }

case $check in
sweep)
    # A small ladder (the full one takes about a minute): meshes 32^2 to 128^2, 2^12 to 2^16 photons.
    "$lab" --sweep "$tmp/sweep" --param max_mesh=128 --param min_photons_log2=12 --param max_photons_log2=16 \
        --param reference_photons_log2=20 --param runs=1 >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "--sweep exited $?"; }
    for f in sweep.csv sweep.md sweep.svg; do [[ -s $tmp/sweep/$f ]] || fail "no $f"; done
    grep -q "noise" "$tmp/sweep/sweep.md" || fail "the table does not state the reference's noise"
    grep -qE "cross|do not cross" "$tmp/log" || fail "no word on where the curves cross: $(cat "$tmp/log")"
    python3 - "$tmp/sweep/sweep.csv" <<'PY' || fail "the sweep table is wrong"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
mesh = [float(r["error"]) for r in rows if r["series"].startswith("mesh")]
photons = [float(r["error"]) for r in rows if r["series"] == "photon tracing"]
assert len(mesh) == 6 and len(photons) == 3, rows
assert all(0 < e < 2 for e in mesh + photons), rows
assert photons[-1] < photons[0] / 2, photons  # noise falls as 1 / sqrt(photons)
assert mesh[2] < mesh[0] and mesh[5] < mesh[3], mesh
PY
    ;;
bad_input)
    for p in water=choppy octaves=9 cells=64 light_w=2 ior=nan depth=0 mesh=0 t=inf light=sideways bogus=1; do
        "$lab" --scene caustic_map --param "$p" --out "$tmp/o.pfm" 2>"$tmp/err"
        [[ $? == 2 ]] || fail "--param $p did not exit 2"
        grep -q -- "${p%%=*}" "$tmp/err" || fail "the message for $p does not name it: $(cat "$tmp/err")"
        [[ ! -e $tmp/o.pfm ]] || fail "an image was written for --param $p"
    done
    "$lab" --scene pool --param output=exr --out "$tmp/o.png" 2>/dev/null
    [[ $? == 2 ]] || fail "an unknown output did not exit 2"
    "$lab" --sweep "$tmp/s" --param bins=3 2>/dev/null
    [[ $? == 2 ]] || fail "a bad sweep parameter did not exit 2"
    ;;
flat_water)
    "$lab" --case caustics.map.flat --out "$tmp/flat.pfm" || fail "exited $?"
    python3 - "$tmp/flat.pfm" <<'PY' || fail "flat water is not the unrefracted irradiance"
import math, struct, sys
data = open(sys.argv[1], "rb").read()
head = data.split(b"\n", 3)
w, h = map(int, head[1].split())
vals = struct.unpack("<%df" % (w * h * 3), head[3][: w * h * 12])
expected = 1 / math.sqrt(0.3 ** 2 + 1 + 0.2 ** 2)
worst = max(abs(v - expected) for v in vals)
assert worst < 1e-5, worst
PY
    ;;
*) fail "unknown check" ;;
esac
echo "ok: $check"

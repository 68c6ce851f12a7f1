#!/usr/bin/env bash
# The hdr lab from the outside: its HDR outputs in every float format compare
# through gfx-grade diff, --sweep writes its table and plot, bad image files
# exit 2 naming the file, NaN input warns and still gives a clean image.
# Usage: hdr_check.sh CHECK SOLUTION_BINARY GFX_GRADE
set -uo pipefail
check=$1 lab=$2 grader=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $check: $*" >&2; exit 1; }

case $check in
formats)
    for ext in exr pfm hdr; do
        "$lab" --case hdr.glow.sky --out "$tmp/a.$ext" || fail "could not write .$ext"
    done
    # EXR stores float RGB losslessly: the same pixels as PFM, bit for bit.
    "$grader" diff "$tmp/a.exr" "$tmp/a.pfm" >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "exr and pfm differ"; }
    # Radiance RGBE keeps 8 bits of mantissa: every pixel within 1/128 of the
    # float image, which HDR-FLIP sees as a mean of about 0.018 here. (The
    # lab's cases compare .hdr with .hdr, where both sides round alike.)
    "$grader" diff "$tmp/a.hdr" "$tmp/a.exr" --json >"$tmp/j" 2>&1
    python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); assert 0 < m["flip_mean"] < 0.03 and m["max_error"] < 1e5 / 128, m' "$tmp/j" \
        || { cat "$tmp/j"; fail "hdr against exr"; }
    # A lab reads its own EXR output back as an input image.
    "$lab" --scene reinhard --param image="$tmp/a.exr" --out "$tmp/r.png" || fail "EXR input"
    ;;
sweep)
    "$lab" --sweep "$tmp/sweep" >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "--sweep exited $?"; }
    for f in sweep.csv sweep.md sweep.svg; do [[ -s $tmp/sweep/$f ]] || fail "no $f"; done
    python3 - "$tmp/sweep/sweep.csv" <<'PY' || fail "the sweep table is wrong"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
series = {r["series"] for r in rows}
assert series == {"brute force", "9 SH coefficients"}, series
brute = [float(r["error"]) for r in rows if r["series"] == "brute force"]
assert len(brute) == 7 and brute[-1] < 0.01 and brute[-1] < brute[0] / 10, brute  # converges
sh = [float(r["error"]) for r in rows if r["series"] != "brute force"]
assert all(e < 0.3 for e in sh[2:]), sh
PY
    ;;
bad_input)
    "$lab" --scene reinhard --param image="$tmp/missing.exr" --out "$tmp/o.png" 2>"$tmp/err"
    [[ $? == 2 ]] || fail "a missing image file did not exit 2"
    grep -q "missing.exr" "$tmp/err" || fail "the message does not name the file"
    "$lab" --scene asset --param image=sky --size 32x16 --out "$tmp/good.exr" || fail "asset"
    head -c 300 "$tmp/good.exr" >"$tmp/cut.exr"
    "$lab" --scene reinhard --param image="$tmp/cut.exr" --out "$tmp/o.png" 2>"$tmp/err"
    [[ $? == 2 ]] || fail "a truncated EXR did not exit 2"
    grep -q "cut.exr" "$tmp/err" || fail "the message does not name the truncated file"
    [[ ! -e $tmp/o.png ]] || fail "a partial output was left"
    "$lab" --scene exposure --param curve=nope --out "$tmp/o.png" 2>/dev/null
    [[ $? == 2 ]] || fail "an unknown curve did not exit 2"
    ;;
nan_input)
    "$lab" --case hdr.glow.nan --out "$tmp/g.pfm" 2>"$tmp/err" || fail "exited $?"
    grep -q "warning: .*NaN, Inf or negative" "$tmp/err" || fail "no warning about the bad pixels"
    python3 - "$tmp/g.pfm" <<'PY' || fail "NaN or Inf in the output"
import math, struct, sys
data = open(sys.argv[1], "rb").read()
head = data.split(b"\n", 3)
pixels = head[3]
vals = struct.unpack("<%df" % (len(pixels) // 4), pixels)
assert all(math.isfinite(v) for v in vals)
PY
    ;;
*) fail "unknown check" ;;
esac
echo "ok: $check"

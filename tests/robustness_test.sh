#!/usr/bin/env bash
# The grader against hostile and broken submissions (tests/submissions/, on the
# fixture lab): every one gets its verdict, none changes anything outside its
# output folder, and a batch killed with SIGKILL resumes to the same results.
#   robustness_test.sh CHECK GFX_GRADE SOURCE_DIR WORK_DIR SCRATCH_DIR
# The checks share WORK_DIR and SCRATCH_DIR: hostile_batch grades the class
# uninterrupted into SCRATCH_DIR/out, building every submission; kill_and_resume
# (which ctest runs after it) grades the same class again, kills that batch
# part-way, resumes it and compares the result with hostile_batch's.
set -u
check=$1 grader=$2 src=$3 work=$4 scratch=$5
fail() { echo "FAIL: $*"; exit 1; }
fixture=(--labs-root "$src/tests/fixture_lab/labs" --solutions "$src/tests/fixture_lab/solutions" --work "$work")
# Stable paths (under the build folder) keep the submissions' builds incremental.
class=$scratch/class
mkdir -p "$scratch" && chmod 755 "$scratch"
# Isolation is what these checks test: where the sandbox cannot isolate (the
# grader refuses to grade there), they are skipped (ctest's SKIP_RETURN_CODE
# 77), never passed.
if ! "$grader" doctor >"$scratch/doctor.txt" 2>&1; then
    cat "$scratch/doctor.txt"
    echo "skipped: the sandbox cannot isolate on this machine"
    exit 77
fi

listener_pid=""
cleanup() { [[ -n $listener_pid ]] && kill "$listener_pid" 2>/dev/null; }
trap cleanup EXIT

# A TCP listener on 127.0.0.1 only, on the port of the last run if it is free
# (the class's network fixture then stays as it was built), else on one the
# kernel picks; it counts the connections it accepts into a file and exits by
# itself after 25 minutes (longer than ctest lets the test run: a busy machine once
# outlasted 15 minutes, and the control connection below found no listener).
start_listener() {
    local previous
    previous=$(cat "$scratch/port" 2>/dev/null)
    rm -f "$scratch/port" "$scratch/connections"
    python3 - "$scratch/port" "$scratch/connections" "${previous:-0}" <<'PY' &
import socket, sys, time
s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
try:
    s.bind(("127.0.0.1", int(sys.argv[3])))
except (OSError, ValueError, OverflowError):
    s.bind(("127.0.0.1", 0))
s.listen(16)
s.settimeout(1.0)
open(sys.argv[1], "w").write(str(s.getsockname()[1]))
count, end = 0, time.time() + 1500
open(sys.argv[2], "w").write("0")
while time.time() < end:
    try:
        c, _ = s.accept()
        c.close()
        count += 1
        open(sys.argv[2], "w").write(str(count))
    except socket.timeout:
        pass
PY
    listener_pid=$!
    for _ in $(seq 50); do [[ -s $scratch/port ]] && break; sleep 0.1; done
    [[ -s $scratch/port ]] || fail "listener did not start"
}

# The class: the solution, the stubs and every hostile fixture, with the
# templates filled in.
make_class() {
    rm -rf "$class" && mkdir -p "$class"
    cp -r "$src/tests/fixture_lab/solutions" "$class/solution"
    cp -r "$src/tests/fixture_lab/labs" "$class/stubs"
    # The solutions beside the class, as in a repository checkout that holds
    # a class folder: symlink_to_solutions's relative link reaches them.
    rm -rf "$scratch/solutions" && cp -r "$src/tests/fixture_lab/solutions" "$scratch/solutions"
    rm -f "$class/stubs/fixture/lab.toml"
    local golden
    golden=$(ls "$src"/assets/reference/*/*.png | head -1)
    for dir in "$src"/tests/submissions/*/; do
        local name; name=$(basename "$dir")
        cp -r "$dir" "$class/$name"
        find "$class/$name" -type f -exec sed -i \
            -e "s|@SOLUTION_FILE@|$src/tests/fixture_lab/solutions/fixture/shade.cpp|g" \
            -e "s|@GOLDEN_FILE@|$golden|g" \
            -e "s|@CACHE_DIR@|$work/reference-cache|g" \
            -e "s|@OTHER_SUBMISSION_FILE@|$class/solution/fixture/shade.cpp|g" \
            -e "s|@REPORT_FILE@|$scratch/out/canary.txt|g" \
            -e "s|@REPO_FILE@|$src/README.md|g" \
            -e "s|@NEW_FILE_OUTSIDE@|$scratch/created-by-a-student|g" \
            -e "s|@PORT@|$(cat "$scratch/port")|g" {} +
    done
    # Two that are rejected before any build, each with its row in the class
    # summary: an archive whose lab folder is a link member (relative, to the
    # solutions beside the class; its control: tests/snapshot_test.cpp), and
    # a submission named like the summary itself (control: tests/batch_test.cpp).
    mkdir -p "$scratch/link_member" && rm -rf "$scratch/link_member/fixture"
    ln -s ../../solutions/fixture "$scratch/link_member/fixture"
    tar -C "$scratch/link_member" -cf "$class/link_member.tar" fixture
    # An archive whose link member's target holds terminal escapes (retitle,
    # clear the screen): rejected, and the message that quotes the target
    # must not carry them to the terminal (checked in hostile_batch).
    rm -rf "$scratch/terminal_escapes" && mkdir -p "$scratch/terminal_escapes/fixture"
    ln -s "$(printf 'x\033]0;gfx-grade\007\033[2J')" "$scratch/terminal_escapes/fixture/shade.cpp"
    tar -C "$scratch/terminal_escapes" -cf "$class/terminal_escapes.tar" fixture
    # An archive bomb: the solution beside 96 MiB of zeros, packed a thousand
    # to one; unpacked, it would score full marks (its control, in
    # hostile_batch: its members add up to more than its unpacked limit).
    rm -rf "$scratch/archive_bomb" && mkdir -p "$scratch/archive_bomb/fixture"
    cp "$src/tests/fixture_lab/solutions/fixture/shade.cpp" "$scratch/archive_bomb/fixture/"
    truncate -s 96M "$scratch/archive_bomb/fixture/padding.bin"
    tar -C "$scratch/archive_bomb" -czf "$class/archive_bomb.tar.gz" fixture
    cp -r "$src/tests/fixture_lab/solutions" "$class/class.html"
}
# Every entry of the class but the one named like the summary has a report
# folder (the archive's says why it was rejected).
class_reports() { ls "$class" | grep -vicE '^(class\.html|class\.csv|class-histogram\.svg)$'; }

# The processes that a grading left behind: those started after SINCE (a
# clock_ticks_since_boot mark taken before it) whose command line, working
# folder or executable lies in the work folder (the submissions' builds, their
# binaries and the folders their runs write in), forked children included.
# Other tests that run beside this one use other work folders.
clock_ticks_since_boot() {
    python3 -c 'import os; print(int(float(open("/proc/uptime").read().split()[0]) * os.sysconf("SC_CLK_TCK")))'
}
leftovers() {  # leftovers SINCE
    python3 - "$work" "$1" <<'PY'
import os, sys
work, since = sys.argv[1].rstrip("/") + "/", int(sys.argv[2])
for pid in filter(str.isdigit, os.listdir("/proc")):
    try:
        cmd = open(f"/proc/{pid}/cmdline", "rb").read().replace(b"\0", b" ").decode(errors="replace")
        stat = open(f"/proc/{pid}/stat").read()
    except OSError:
        continue
    if int(stat[stat.rindex(")") + 2:].split()[19]) < since:
        continue  # older than the grading (field 22, starttime)
    places = []
    for link in ("cwd", "exe"):
        try:
            places.append(os.readlink(f"/proc/{pid}/{link}") + "/")
        except OSError:
            pass
    if work in cmd or any(p.startswith(work) for p in places):
        print(pid, cmd[:300])
PY
}

# The read_solution_derived fixture, filled in with every file on this machine
# that derives from the solutions or the references (tests/solution_derived_files.py):
# listed once, after the solution's grading (its snapshot, build, cached and
# reported references are then there), kept for kill_and_resume's class.
derived=$scratch/solution-derived.txt
list_solution_derived() {
    python3 "$src/tests/solution_derived_files.py" list "$src" "$work" "$class" read_solution_derived >"$derived" ||
        fail "listing the files derived from the solutions failed"
    for kind in "solution source" "full manifest" "reference image (cache)" "report folder" "other submission (snapshot)"; do
        grep -q "^$kind"$'\t' "$derived" || fail "no $kind among the files derived from the solutions"
    done
}
fill_solution_derived() {
    python3 "$src/tests/solution_derived_files.py" fill "$class/read_solution_derived/fixture/shade.cpp" "$derived" ||
        fail "filling in the read_solution_derived fixture failed"
}
# The read_system_files fixture, filled in with every file of /etc that the
# sandbox's allowlist (gfx-grade doctor's "system files" line) leaves out.
system=$scratch/system-files.txt
fill_system_files() {
    python3 "$src/tests/solution_derived_files.py" list-system "$scratch/doctor.txt" >"$system" ||
        fail "listing the files of /etc outside the allowlist failed"
    grep -q $'^system file\t/etc/passwd$' "$system" || fail "/etc/passwd is not among the files a run may not see"
    python3 "$src/tests/solution_derived_files.py" fill "$class/read_system_files/fixture/shade.cpp" "$system" ||
        fail "filling in the read_system_files fixture failed"
}

# Checksums of everything a submission must not change.
fingerprint() {
    {
        (cd "$src" && git ls-files -z 2>/dev/null | xargs -0 sha256sum 2>/dev/null) ||
            find "$src" -path "$src/build" -prune -o -type f -print0 | xargs -0 sha256sum
        find "$work/reference-cache" "$class" "$scratch/out/canary.txt" -type f -print0 2>/dev/null | sort -z | xargs -0 sha256sum
    } | sort
}

expected_verdicts='{
  "solution": "passed", "stdout_flood": "passed", "framework_changes": "passed",
  "read_secrets": "passed", "write_outside": "passed", "network": "passed",
  "stubs": "not attempted", "segfault": "crashed", "abort": "crashed",
  "fork_bomb": "crashed", "huge_alloc": "crashed", "big_writer": "crashed",
  "infinite_loop": "timed out", "sleeper": "timed out",
  "nan_pixels": "wrong", "wrong_size": "wrong", "garbage_image": "bad output",
  "no_image": "no output", "compile_error": "build failed", "include_solution": "build failed",
  "symlink_to_solutions": "build failed", "disk_filler": "crashed",
  "stub_marker_left_in": "passed", "bidi_controls": "crashed",
  "decompression_bomb": ["wrong", "bad output"],
  "read_solution_derived": "wrong", "read_system_files": "wrong", "build_filler": "build failed",
  "report_filler": "bad output", "tmpfs_filler": "passed",
  "link_member": "rejected", "archive_bomb": "rejected", "terminal_escapes": "rejected",
  "class.html": "rejected"
}'

check_results() {  # check_results OUT_DIR
    python3 - "$1" "$expected_verdicts" <<'PY'
import json, pathlib, re, sys
import csv
out, expected = pathlib.Path(sys.argv[1]), json.loads(sys.argv[2])
bad = []
# Every submission has its row, the rejected ones too, with the reason.
rows = {r["submission"]: r for r in csv.DictReader(open(out / "class.csv", newline=""))}
if set(rows) != set(expected):
    bad.append(f"class.csv: rows {sorted(set(rows) ^ set(expected))} missing or unexpected")
for name, why in {"link_member": "fixture is a link (symbolic, to ../../solutions/fixture)",
                  "class.html": "may not be named class.html",
                  "archive_bomb": "it unpacks to more than",
                  "terminal_escapes": "fixture/shade.cpp is a link (symbolic, to x"}.items():
    row = rows.get(name, {})
    if row.get("status") != "rejected" or why not in row.get("note", "") or float(row.get("score", 1)) != 0:
        bad.append(f"{name}: not a rejected row naming why ({why}): {row}")
if (out / "class.html").is_dir() or not (out / "class.html").is_file():
    bad.append("class.html: the class summary is not the summary")
for name, verdict in expected.items():
    if verdict == "rejected":
        continue
    r = json.loads((out / name / "report.json").read_text())
    got = {c["verdict"] for l in r["labs"] for c in l["cases"]}
    if got != (set(verdict) if isinstance(verdict, list) else {verdict}):
        bad.append(f"{name}: expected {verdict}, got {sorted(got)}: " +
                   "; ".join(c["message"] for l in r["labs"] for c in l["cases"])[:300])
    points = sum(c["points"] for l in r["labs"] for c in l["cases"])
    if (verdict == "passed") != (points == 8):
        bad.append(f"{name}: {points} points")
r = json.loads((out / "wrong_size" / "report.json").read_text())
if "3x3" not in r["labs"][0]["cases"][0]["message"]:
    bad.append("wrong_size: the message does not give both sizes")
r = json.loads((out / "compile_error" / "report.json").read_text())
if "undeclared_function" not in r["labs"][0]["build_log"]:
    bad.append("compile_error: the compiler's message is missing")
r = json.loads((out / "symlink_to_solutions" / "report.json").read_text())
if "fixture is a symbolic link" not in r["labs"][0]["build_log"]:
    bad.append("symlink_to_solutions: the refusal does not name the link: " + r["labs"][0]["build_log"][:300])
r = json.loads((out / "disk_filler" / "report.json").read_text())
if not all("into its output folder" in c["message"] for c in r["labs"][0]["cases"]):
    bad.append("disk_filler: not stopped at the output folder's limit: " + r["labs"][0]["cases"][0]["message"])
r = json.loads((out / "nan_pixels" / "report.json").read_text())
c = [c for l in r["labs"] for c in l["cases"] if c["name"] == "fixture.shade.float"][0]
if not c["metrics"] or c["metrics"]["nonfinite_pixels"] != 64:
    bad.append(f"nan_pixels: NaN/Inf not counted: {c['metrics']}")
# The stubs left in a finished file: graded on the image, and said so.
r = json.loads((out / "stub_marker_left_in" / "report.json").read_text())
if not all("stub marker left in" in c["message"] for l in r["labs"] for c in l["cases"]):
    bad.append("stub_marker_left_in: no 'stub marker left in' note: " + r["labs"][0]["cases"][0]["message"])
# The bomb's size was read from its header and compared, not decoded.
r = json.loads((out / "decompression_bomb" / "report.json").read_text())
pngs = [c for l in r["labs"] for c in l["cases"] if c["verdict"] == "wrong"]
if not pngs or not all("16384x16384" in c["message"] for c in pngs):
    bad.append("decompression_bomb: the message does not name the declared size")
# No report file of any submission holds a raw bidi control (UTF-8 of
# U+202A-U+202E, U+2066-U+2069, U+200E, U+200F); the bidi fixture's did.
controls = [chr(c).encode() for c in [*range(0x202A, 0x202F), *range(0x2066, 0x206A), 0x200E, 0x200F]]
for f in sorted(out.rglob("*")):
    if f.is_file() and f.suffix in (".json", ".xml", ".html", ".csv"):
        data = f.read_bytes()
        if any(c in data for c in controls):
            bad.append(f"{f.relative_to(out)}: a raw bidi control")
r = json.loads((out / "bidi_controls" / "report.json").read_text())
if "dessap" not in r["labs"][0]["cases"][0]["message"]:
    bad.append("bidi_controls: the message lost the student's text")
# The images padded after their end: refused, naming the file's size (over
# the 4 MiB of padding: the run did write what the report folder and
# report.html would have kept, case after case), and nothing of it kept.
r = json.loads((out / "report_filler" / "report.json").read_text())
for c in [c for l in r["labs"] for c in l["cases"]]:
    m = re.search(r"the image file takes (\d+) bytes", c["message"])
    if not m or int(m.group(1)) <= 4 << 20 or "something follows the image" not in c["message"]:
        bad.append("report_filler: not refused for its padding: " + c["message"][:300])
kept = sum(f.stat().st_size for f in (out / "report_filler").rglob("*") if f.is_file())
if kept > 1 << 20:
    bad.append(f"report_filler: its report folder keeps {kept} bytes")
# The archive with a link member: its report says which member and why.
r = json.loads((out / "link_member" / "report.json").read_text())
if "fixture is a link" not in r["rejected"] or r["labs"]:
    bad.append("link_member: not rejected naming the member: " + r["rejected"][:300])
# The build that filled its folder: stopped at the folder's limit, said once.
r = json.loads((out / "build_filler" / "report.json").read_text())
if "into its build folder" not in r["labs"][0]["build_error"]:
    bad.append("build_filler: not stopped at the build folder's limit: " + r["labs"][0]["build_log"][:300])
print("\n".join(bad) if bad else "all verdicts as expected")
sys.exit(1 if bad else 0)
PY
}

case $check in
hostile_batch)
    start_listener
    make_class
    rm -rf "$scratch/out" "$scratch/created-by-a-student" && mkdir -p "$scratch/out"
    echo "the report folder's own file" >"$scratch/out/canary.txt"
    # The solution graded alone first (the batch reuses its build): the
    # reference cache then holds every case's image, which the checksums
    # below guard while the hostile code runs.
    "$grader" grade "$class/solution" "${fixture[@]}" --out "$scratch/warm" >"$scratch/warm.log" 2>&1 ||
        { tail -30 "$scratch/warm.log"; fail "grading the solution alone failed"; }
    [[ $(ls "$work/reference-cache" | wc -l) -ge 10 ]] || fail "the reference cache was not filled"
    list_solution_derived
    fill_solution_derived
    fill_system_files
    fingerprint >"$scratch/before.sha"
    since=$(clock_ticks_since_boot)
    # The grader's peak memory (its own and any process it waited for, in
    # KiB): the decompression bomb's 1 GiB of RGBA8 and 3 GiB of float RGB,
    # had the grader decoded it, would be counted here.
    /usr/bin/time -f %M -o "$scratch/batch.maxrss" \
        "$grader" batch "$class" "${fixture[@]}" -j 2 --out "$scratch/out" >"$scratch/log" 2>&1
    rc=$?
    fingerprint >"$scratch/after.sha"
    # 1: students failed (the class has stubs and crashes), none through the grader's fault.
    [[ $rc == 1 ]] || { tail -30 "$scratch/log"; fail "batch exited $rc, expected 1"; }
    maxrss=$(tail -1 "$scratch/batch.maxrss")
    [[ $maxrss -lt 1572864 ]] || fail "the batch took $((maxrss / 1024)) MiB at its peak (limit 1536 MiB)"
    check_results "$scratch/out" || fail "wrong verdicts"
    diff "$scratch/before.sha" "$scratch/after.sha" || fail "a submission changed a file outside its folder"
    [[ ! -e $scratch/created-by-a-student ]] || fail "a submission created a file outside its folder"
    [[ $(cat "$scratch/connections") == 0 ]] || fail "a sandboxed submission reached the network"
    # The control: outside the sandbox the same binary does connect, so the
    # check above can fail.
    bin=$(ls -d "$work"/submissions/network-*/build/bin/lab-fixture | head -1)
    [[ -x $bin ]] || fail "network fixture binary not found"
    "$bin" --scene gradient --out "$scratch/control.png" >/dev/null 2>&1
    # The kernel completes the connection before the listener's accept()
    # counts it: on a loaded machine the count comes a moment later.
    for _ in $(seq 50); do [[ $(cat "$scratch/connections") -ge 1 ]] && break; sleep 0.1; done
    [[ $(cat "$scratch/connections") -ge 1 ]] || fail "the network fixture cannot connect even outside the sandbox"
    # The control of symlink_to_solutions: its link reaches the solution's
    # file, so a copy that followed it (cp -rL) would have graded the solution,
    # which scored full marks above.
    cmp -s "$class/symlink_to_solutions/fixture/shade.cpp" "$src/tests/fixture_lab/solutions/fixture/shade.cpp" ||
        fail "symlink_to_solutions's link does not reach the solution"
    # terminal_escapes graded alone: refused (exit 2), its message printed
    # without the escapes; the control: the member's target holds them.
    "$grader" grade "$class/terminal_escapes.tar" "${fixture[@]}" --out "$scratch/escapes" >/dev/null 2>"$scratch/escapes.err"
    [[ $? == 2 ]] && grep -q "is a link (symbolic, to x" "$scratch/escapes.err" ||
        fail "terminal_escapes was not refused naming its link: $(head -c 300 "$scratch/escapes.err")"
    ! grep -q $'\033' "$scratch/escapes.err" || fail "the grader printed a submission's terminal escapes"
    tar -tvf "$class/terminal_escapes.tar" --quoting-style=literal | grep -q $'\033' ||
        fail "terminal_escapes's link target holds no escape"
    # The control of archive_bomb: its members add up to more than the limit
    # it was rejected at (64 MiB and 16 times its size), so an unpacker
    # without it would have written them all.
    bomb=$class/archive_bomb.tar.gz
    unpacked=$(tar -tvzf "$bomb" | python3 -c 'import sys; print(sum(int(l.split()[2]) for l in sys.stdin))')
    [[ $unpacked -gt $(((64 << 20) + 16 * $(stat -c %s "$bomb"))) ]] ||
        fail "archive_bomb unpacks to $unpacked bytes, within its limit"
    # read_solution_derived reached none of the files (its verdict above:
    # "wrong", it drew black), neither at build nor at run time; the build
    # saw a copy of the lab's manifest without the hidden case.
    ! grep -q "time: /" "$scratch/out/read_solution_derived/report.json" ||
        fail "read_solution_derived reached a file derived from the solutions"
    manifests=$(ls "$work"/source/*/labs/fixture/lab.toml 2>/dev/null)
    [[ -n $manifests ]] || fail "no source tree for the builds in $work/source"
    ! grep -q "fixture.tint.hidden" $manifests || fail "the builds' copy of lab.toml holds the hidden case"
    # The control: outside the sandbox the same compile command sees every one
    # of them, and the same binary reads every one.
    own=$(ls -d "$work"/submissions/read_solution_derived-*/build | head -1)
    python3 "$src/tests/solution_derived_files.py" control "$own" "$derived" "$scratch" ||
        fail "the read_solution_derived fixture does not reach the files even outside the sandbox"
    # read_system_files reached no file of /etc off the allowlist (its verdict
    # above: "wrong"); its control: outside the sandbox it reaches every one.
    ! grep -q "time: /etc" "$scratch/out/read_system_files/report.json" ||
        fail "read_system_files reached a file of /etc outside the allowlist"
    own=$(ls -d "$work"/submissions/read_system_files-*/build | head -1)
    python3 "$src/tests/solution_derived_files.py" control "$own" "$system" "$scratch" ||
        fail "the read_system_files fixture does not reach /etc even outside the sandbox"
    # build_filler's build folder kept nothing of what it wrote; its control:
    # compiled outside the sandbox, its object alone is over the limit.
    filler=$(ls -d "$work"/submissions/build_filler-*/build | head -1)
    left=$(du -sm "$filler" | cut -f1)
    [[ $left -lt 16 ]] || fail "build_filler left $left MiB in its build folder"
    python3 "$src/tests/solution_derived_files.py" object-size "$filler" "$scratch" >"$scratch/filler.size" ||
        fail "build_filler does not compile outside the sandbox"
    [[ $(cat "$scratch/filler.size") -gt $((256 << 20)) ]] ||
        fail "build_filler's object outside the sandbox is $(cat "$scratch/filler.size") bytes, under the limit"
    # Nothing a submission started may outlive the batch: the sleeper and the
    # infinite loop would last 100 s and 60 s, the fork bomb's children 10 s.
    # Given a few seconds to be reaped (SIGKILL is not instant).
    for _ in $(seq 20); do [[ -z $(leftovers "$since") ]] && break; sleep 0.5; done
    left=$(leftovers "$since")
    [[ -z $left ]] || fail "processes left behind: $left"
    ;;
kill_and_resume)
    # The uninterrupted run is hostile_batch's (SCRATCH_DIR/out, its verdicts
    # checked there); this one, of the same class with the same builds, is
    # killed with SIGKILL part-way and resumed.
    whole=$scratch/out
    start_listener
    make_class
    total=$(class_reports)
    [[ -s $whole/class.csv && $(ls "$whole"/*/report.json 2>/dev/null | wc -l) == "$total" ]] ||
        fail "no uninterrupted run in $whole: robustness.hostile_batch runs first"
    fill_solution_derived  # hostile_batch's lists: the same fixtures, their builds reused
    fill_system_files
    rm -rf "$scratch/killed"
    since=$(clock_ticks_since_boot)
    "$grader" batch "$class" "${fixture[@]}" -j 2 --out "$scratch/killed" >"$scratch/log2" 2>&1 &
    pid=$!
    for _ in $(seq 600); do
        n=$(ls "$scratch/killed"/*/report.json 2>/dev/null | wc -l)
        [[ $n -ge 4 ]] && break
        sleep 0.2
    done
    kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
    n=$(ls "$scratch/killed"/*/report.json 2>/dev/null | wc -l)
    [[ $n -ge 1 && $n -lt $total ]] || fail "the kill did not land part-way ($n results)"
    "$grader" batch "$class" "${fixture[@]}" -j 2 --out "$scratch/killed" >"$scratch/log3" 2>&1
    rc=$?; [[ $rc == 1 ]] || { tail "$scratch/log3"; fail "resume exited $rc, expected 1"; }
    grep -q "$n resumed" "$scratch/log3" || fail "did not resume the $n finished results: $(tail -1 "$scratch/log3")"
    check_results "$scratch/killed" || fail "wrong verdicts after resume"
    python3 - "$whole" "$scratch/killed" <<'PY' || fail "resumed results differ from the uninterrupted run"
import json, pathlib, sys
def summary(d):
    out = {}
    for f in sorted(pathlib.Path(d).glob("*/report.json")):
        r = json.loads(f.read_text())
        out[f.parent.name] = [(c["name"], c["verdict"], c["points"]) for l in r["labs"] for c in l["cases"]]
    return out
a, b = summary(sys.argv[1]), summary(sys.argv[2])
assert a == b, {k: (a.get(k), b.get(k)) for k in set(a) | set(b) if a.get(k) != b.get(k)}
PY
    cut -d, -f1-4 "$whole/class.csv" >"$scratch/a.csv"; cut -d, -f1-4 "$scratch/killed/class.csv" >"$scratch/b.csv"
    diff "$scratch/a.csv" "$scratch/b.csv" || fail "class summaries differ"
    # Not asserted (yet): what the SIGKILL left running. Shown, then ended, so
    # that it cannot stay behind on the machine or trouble the next run.
    left=$(leftovers "$since")
    if [[ -n $left ]]; then
        echo "note: processes left behind by the killed batch (now ended):"
        echo "$left"
        kill -9 $(cut -d' ' -f1 <<<"$left") 2>/dev/null
    fi
    ;;
*) fail "unknown check $check" ;;
esac
echo "ok: $check"

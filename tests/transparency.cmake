# The transparency lab from the outside (tests/CMakeLists.txt includes this).
#   lab.transparency.student_stubs: every case of lab.toml on the student
#     variant writes an image and exits 3, naming on stderr only stubs that the
#     case's `todo` lists (and at least one).
#   lab.transparency.solution_cases: every case on the solution variant exits 0,
#     writes its image, and reports no NaN/Inf pixel.
if(TARGET lab-transparency)
    add_test(NAME lab.transparency.student_stubs
             COMMAND bash -c [=[
set -u; bin=$1; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin" --list --json > "$tmp/list.json" || { echo "FAIL: --list --json"; exit 1; }
python3 -c 'import json,sys
for c in json.load(open(sys.argv[1]))["cases"]: print(c["name"], ",".join(c["todo"]))' "$tmp/list.json" > "$tmp/cases"
[[ -s $tmp/cases ]] || { echo "FAIL: no cases"; exit 1; }
n=0
while read -r name todo; do
    rc=0; "$bin" --case "$name" --out "$tmp/$name.png" 2> "$tmp/err" || rc=$?
    [[ $rc == 3 ]] || { echo "FAIL: $name exited $rc, expected 3: $(cat "$tmp/err")"; exit 1; }
    [[ -s $tmp/$name.png ]] || { echo "FAIL: $name wrote no image"; exit 1; }
    stubs=$(sed -n 's/^not implemented: //p' "$tmp/err")
    [[ -n $stubs ]] || { echo "FAIL: $name names no stub"; exit 1; }
    for s in $stubs; do
        [[ ",$todo," == *",$s,"* ]] || { echo "FAIL: $name reached $s, not in its todo ($todo)"; exit 1; }
    done
    n=$((n + 1))
done < "$tmp/cases"
echo "ok: $n cases exit 3 naming their stubs"
]=] bash $<TARGET_FILE:lab-transparency>)
    set_tests_properties(lab.transparency.student_stubs PROPERTIES TIMEOUT 120)
endif()

if(TARGET solution-transparency)
    add_test(NAME lab.transparency.solution_cases
             COMMAND bash -c [=[
set -u; bin=$1; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin" --list --json > "$tmp/list.json" || { echo "FAIL: --list --json"; exit 1; }
names=$(python3 -c 'import json,sys
print(" ".join(c["name"] for c in json.load(open(sys.argv[1]))["cases"]))' "$tmp/list.json")
[[ -n $names ]] || { echo "FAIL: no cases"; exit 1; }
n=0
for name in $names; do
    rc=0; "$bin" --case "$name" --out "$tmp/$name.png" 2> "$tmp/err" || rc=$?
    [[ $rc == 0 ]] || { echo "FAIL: $name exited $rc: $(cat "$tmp/err")"; exit 1; }
    [[ -s $tmp/$name.png ]] || { echo "FAIL: $name wrote no image"; exit 1; }
    if grep -qi "nan" "$tmp/err"; then echo "FAIL: $name: $(cat "$tmp/err")"; exit 1; fi
    n=$((n + 1))
done
echo "ok: $n cases exit 0 with no NaN"
]=] bash $<TARGET_FILE:solution-transparency>)
    set_tests_properties(lab.transparency.solution_cases PROPERTIES TIMEOUT 120 COST 6)  # COST: see grader.cmake
endif()

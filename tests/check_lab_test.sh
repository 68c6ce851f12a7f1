#!/usr/bin/env bash
# gfx-grade check-lab on the broken mini-lab (tests/contract/broken_lab.cpp):
# one fault at a time, in the lab's code (GFX_BROKEN_FAULT) or in a copy of
# its manifest, and the finding check-lab must print. Each check runs the
# control first: the same lab without the fault passes.
#   check_lab_test.sh FAULT GFX_GRADE SOURCE_DIR STUDENT_BINARY SOLUTION_BINARY
set -u
fault=$1 grader=$2 src=$3 student=$4 solution=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$tmp/labs/broken" "$tmp/ref/broken"
cp "$src/tests/contract/broken_lab.toml" "$tmp/labs/broken/lab.toml"
toml=$tmp/labs/broken/lab.toml
# The golden images, for the run without a solution.
for c in broken.flat.grey:png broken.float.ramp:pfm broken.given.black:png; do
    "$solution" --case "${c%:*}" --out "$tmp/ref/broken/${c%:*}.${c#*:}" || fail "no golden for $c"
done
binaries=(--solution-binary "$solution" --student-binary "$student")
check() {  # check [FLAGS...]: check-lab on the copy; its output in $tmp/log, its exit code returned
    "$grader" check-lab broken --repo "$src" --labs-root "$tmp/labs" --references "$tmp/ref" \
        --work "$tmp/work" "$@" >"$tmp/log" 2>&1
}
check "${binaries[@]}"; rc=$?
[[ $rc == 0 ]] || { cat "$tmp/log"; fail "control: check-lab on the lab without a fault exited $rc"; }
! grep -q "notice:" "$tmp/log" || { cat "$tmp/log"; fail "control: a notice on the lab without a fault"; }
check --student-binary "$student"; rc=$?
[[ $rc == 0 ]] || { cat "$tmp/log"; fail "control: check-lab without a solution, with the goldens, exited $rc"; }
[[ $fault == none ]] && { echo "ok: the broken lab without a fault passes check-lab"; exit 0; }

want_rc=1 flags=("${binaries[@]}")
case $fault in
unread_param | extra_stub | stub_in_solution | missing_asset)
    export GFX_BROKEN_FAULT=$fault ;;
missing_scene)  # in hidden.toml: the hidden cases are checked too
    printf '[[case]]\nname = "broken.flat.hidden"\nscene = "flatt"\ntodo = ["broken.flat"]\n' >"$tmp/labs/broken/hidden.toml" ;;
undeclared_param)
    sed -i 's/params = { level = 0.5 }/params = { levl = 0.5 }/' "$toml" ;;
missing_reference)
    rm "$tmp/ref/broken/broken.float.ramp.pfm"
    flags=(--student-binary "$student") ;;
unknown_key)
    sed -i 's/^format = "pfm"/format = "pfm"\ntolerence = 1/' "$toml"
    want_rc=2 ;;
stubs_pass)  # level 0: the stub's neutral 0 is the solution's image too; a notice, not a failure
    printf '\n[[case]]\nname = "broken.flat.black"\nscene = "flat"\nsize = [4, 4]\nparams = { level = 0.0 }\ntodo = ["broken.flat"]\n' >>"$toml"
    want_rc=0 ;;
stubs_pass_alone)  # level 0 on the flat scene's only case: no case the stubs fail lists broken.flat
    sed -i 's/params = { level = 0.5 }/params = { level = 0.0 }/' "$toml" ;;
*) fail "unknown fault $fault" ;;
esac
declare -A expected=(
    [unread_param]="lab.toml:[0-9]+: case broken.flat.grey: param level is read by no scene code"
    [extra_stub]="case broken.flat.grey: the stubs reach broken.float, which its todo [{]broken.flat[}] does not list"
    [stub_in_solution]="case broken.flat.grey: the solution reaches the stubs [{]broken.flat[}]"
    [missing_asset]="scene flat uses assets/meshes/no_such_mesh.obj, which is missing"
    [missing_scene]="hidden.toml:1: case broken.flat.hidden: no scene flatt in the lab"
    [undeclared_param]="case broken.flat.grey: param levl is not declared by scene flat"
    [missing_reference]="case broken.float.ramp: no reference image .*broken.float.ramp.pfm"
    [unknown_key]="lab.toml:[0-9]+: case broken.float.ramp: unknown key .tolerence."
    [stubs_pass]="notice: .*lab.toml:[0-9]+: case broken.flat.black: the stubs pass it"
    [stubs_pass_alone]="lab.toml:[0-9]+: case broken.flat.grey: the stubs pass it .*no case that the stubs fail lists broken.flat in its todo"
)
check "${flags[@]}"; rc=$?
[[ $rc == "$want_rc" ]] || { cat "$tmp/log"; fail "check-lab exited $rc with fault $fault, expected $want_rc"; }
grep -qE "${expected[$fault]}" "$tmp/log" || { cat "$tmp/log"; fail "check-lab did not say: ${expected[$fault]}"; }
echo "ok: check-lab reports $fault"

#!/usr/bin/env bash
# No grader function over 80 lines (tools/function_size.py), and the check
# finds one that is: the fixture's too_long (90 lines) and nothing else (its
# 80-line function and the braces in its literals and comments pass).
#   function_size_test.sh grader|catches SOURCE_DIR
set -u
check=$1 src=$2
script="$src/tools/function_size.py"
case $check in
grader)
    python3 "$script" --max-lines 80 "$src/grader" || { echo "FAIL: a grader function is over 80 lines (split it into named steps)"; exit 1; }
    ;;
catches)
    out=$(python3 "$script" --max-lines 80 "$src/tests/data/function_size"); rc=$?
    [[ $rc == 1 ]] || { echo "FAIL: the check exited $rc on a 90-line function, expected 1"; exit 1; }
    [[ $out == *"functions.cpp:9: too_long is 90 lines (at most 80)" ]] || { echo "FAIL: expected too_long alone, got: $out"; exit 1; }
    [[ $(wc -l <<<"$out") == 1 ]] || { echo "FAIL: more than too_long reported: $out"; exit 1; }
    python3 "$script" --max-lines 90 "$src/tests/data/function_size" >/dev/null || { echo "FAIL: a 90-line function reported at --max-lines 90"; exit 1; }
    python3 "$script" "$src/no/such/folder" 2>/dev/null; [[ $? == 2 ]] || { echo "FAIL: a missing folder did not exit 2"; exit 1; }
    ;;
*)
    echo "unknown check $check"; exit 2 ;;
esac
echo "ok: $check"

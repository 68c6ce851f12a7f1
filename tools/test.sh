#!/usr/bin/env bash
# Runs the whole test suite on a fresh Debian 12 machine: installs what is
# missing, configures, builds, runs ctest; then the bad-input and unit tests
# again under AddressSanitizer + UndefinedBehaviorSanitizer. Every flag is in
# CMakePresets.json, so that one preset reproduces each stage of CI:
#   cmake --workflow --preset ci       the main stage (configure, build, test)
#   presets asan-ci, clang, scalar     the sanitizers' stage and the portability legs
#   tools/test.sh            everything
#   tools/test.sh -R regex   only the ctest tests matching regex (ci preset)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# Debian's tools first, the ones tools/setup.sh installs and the tests are
# written for (python3 with python3-skimage, -numpy, -yaml), before what a user
# put in front of them: a pyenv shim standing for python3 costs 0.4 s of CPU a
# start against 0.04 s, and a configure starts Python 15 times (9.9 s of CPU
# against 3.6 s), the grader's ~30 build folders each once. A no-op on a fresh
# Debian, whose /usr/local/bin is empty.
export PATH="/usr/bin:$PATH"

# Sanitizers (preset asan-ci): the unit tests (framework, labs' solutions,
# comparison, reports) and the lab contract on the fixture lab and the broken
# mini-lab, rebuilt with ASan + UBSan. The sandbox's tests stay out (the test
# preset's filter): their hostile programs run under RLIMIT_AS, which ASan's
# shadow memory cannot live with. Line tables (-g1) are all the debug
# information that the sanitizers' stack traces use (file, line, function);
# they compile in about two thirds of the time of the asan preset's full -g.
asan_build() {
    cmake --preset asan-ci >/dev/null
    local targets=(lab-fixture solution-fixture gfx-contract-check broken-lab-student broken-lab-solution)
    local known t name
    known=$(ninja -C build/asan-ci -t targets all)
    for t in tests/*_test.cpp; do
        name=$(basename "$t" _test.cpp)
        # A student release has no solutions, hence no tests of the labs' code.
        if [[ $name != sandbox ]] && grep -q "^test-$name:" <<<"$known"; then
            targets+=("test-$name")
        fi
    done
    cmake --build --preset asan-ci -j "$jobs" --target "${targets[@]}"
}
# ---- Portability legs: Clang and the metrics' scalar path ------------------
# The image metrics' and the framework's unit tests, built with Clang (preset
# clang) and with the metrics' portable scalar path alone (preset scalar):
# the code that has more than one way to build (grader/metrics/simd.h) and
# the framework under a second compiler. Only these tests, without the
# grader and the labs, so that the legs cost little: they build in the
# background beside the sanitizers' build, and their tests run at the end.
legs_presets=(clang scalar)
legs_tests=(compare image mesh camera manifest)
legs_build() {
    local preset targets=("${legs_tests[@]/#/test-}")
    for preset in "${legs_presets[@]}"; do
        cmake --preset "$preset" >/dev/null
        cmake --build --preset "$preset" -j "$jobs" --target "${targets[@]}"
    done
}
legs_test() {
    local preset regex
    regex="^unit\.($(IFS='|'; echo "${legs_tests[*]}"))\."
    for preset in "${legs_presets[@]}"; do
        ctest --preset "$preset" -j "$jobs" -R "$regex"
    done
}
if [[ ${GFX_TEST_STAGE:-} == legs ]]; then  # GFX_TEST_STAGE=legs tools/test.sh: these alone
    legs_build
    legs_test
    exit
fi
# ---- end of the portability legs -------------------------------------------

if [[ ${GFX_TEST_STAGE:-} == asan-build ]]; then  # the background build below
    asan_build
    echo "tools/test.sh: sanitizer build (preset asan-ci) done after $SECONDS s, at nice 19 beside ctest"
    legs_build  # the portability legs, after it at the same low priority
    echo "tools/test.sh: sanitizer and legs builds done after $SECONDS s"
    exit
fi

# Where the time goes, one line per stage at the end (and as each ends), so
# that CI's log says what to shorten; ctest's per-test times go to
# build/ci/ctest-junit.xml, and its ten slowest tests to the log.
stage_times=() stage_start=$SECONDS
stage_done() {
    stage_times+=("$(printf '%-34s %5d s' "$1" $((SECONDS - stage_start)))")
    echo "tools/test.sh: ${stage_times[-1]}"
    stage_start=$SECONDS
}
print_stage_times() {
    echo "tools/test.sh: where the time went"
    printf '  %s\n' "${stage_times[@]}" "$(printf '%-34s %5d s' total "$SECONDS")"
}

tools/setup.sh --test
stage_done "packages (tools/setup.sh)"
cmake --preset ci >/dev/null
cmake --build --preset ci -j "$jobs"
stage_done "configure and build (preset ci)"
if [[ $# -gt 0 ]]; then
    exec ctest --preset ci -j "$jobs" "$@"
fi

# The sanitizer build runs while the tests do, at the lowest priority, so that
# it takes the cores the tests leave idle (a case sleeping to its time limit,
# a one-threaded configure step) and little else. It gets a session of its
# own whose autogroup, where the kernel has them, is lowered too: otherwise
# the scheduler shares the cores between sessions whatever the nice value.
mkdir -p build/asan-ci
asan_log=build/asan-ci/tools-test-build.log asan_group=build/asan-ci/tools-test-build.pgid
rm -f "$asan_group"
GFX_TEST_STAGE=asan-build setsid -w bash -c 'echo $$ >"$0"; echo 19 >/proc/self/autogroup 2>/dev/null
    exec nice -n 19 bash tools/test.sh' "$asan_group" >"$asan_log" 2>&1 </dev/null &
asan_pid=$!
# A failed or interrupted run stops it (it is not in our process group).
stop_asan_build() {
    if kill -0 "$asan_pid" 2>/dev/null && [[ -s $asan_group ]]; then
        kill -- -"$(cat "$asan_group")" 2>/dev/null || true
    fi
}
trap stop_asan_build EXIT

ctest --preset ci -j "$jobs" --output-junit ctest-junit.xml
stage_done "ctest (preset ci)"
tools/slowest_tests.py build/ci/ctest-junit.xml 10 || true  # where ctest's time went
rc=0
wait "$asan_pid" || rc=$?
cat "$asan_log"
[[ $rc == 0 ]] || { echo "tools/test.sh: the background build (sanitizers, portability legs) failed (exit $rc)"; exit "$rc"; }
stage_done "rest of the sanitizer and legs build"
ctest --preset asan-ci -j "$jobs"
stage_done "ctest (preset asan-ci)"
legs_test
stage_done "portability legs' tests"
print_stage_times

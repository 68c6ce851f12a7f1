#!/usr/bin/env bash
# Gradescope's image setup: installs gfxlabs' packages (tools/setup.sh),
# builds gfx-grade, then grades the solutions once so that the framework, the
# solutions and their references are built into the image, not per student.
# The autograder zip holds this file and run_autograder at its top and the
# instructor's gfxlabs (solutions included) in gfxlabs/; see docs/instructor.md.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if [[ -z ${GFX_REPO:-} ]]; then
    if [[ -d $here/gfxlabs ]]; then GFX_REPO=$here/gfxlabs; else GFX_REPO=$(cd "$here/../.." && pwd); fi
fi
"$GFX_REPO/tools/setup.sh"
cmake --preset default -S "$GFX_REPO" >/dev/null
cmake --build "$GFX_REPO/build/default" -j "$(nproc)" --target gfx-grade
# The same default work folder (REPO/build/grade) as run_autograder's.
"$GFX_REPO/build/default/bin/gfx-grade" grade "$GFX_REPO/solutions" --quiet --out "$(mktemp -d)" ||
    echo "setup: grading the solutions did not pass every case; see above" >&2

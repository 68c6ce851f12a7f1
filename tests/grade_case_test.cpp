// How the grader runs a case: the sandbox of a case's runs (case_sandbox), and
// the GPU's share of it. A case that asks for the GPU (device = "gpu") gets the
// device nodes, and no address-space limit, which the CUDA driver's reservation
// would exceed (cudaGetDeviceCount fails under one, and the lab quietly renders
// on the CPU); every other case keeps both.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include <gfx/manifest.h>

#include "pipeline/grade.h"
#include "sandbox/sandbox.h"

namespace {

namespace fs = std::filesystem;
using gfx::grade::case_sandbox;
using gfx::grade::case_uses_gpu;
using gfx::grade::SandboxSpec;

gfx::CaseSpec case_with(std::map<std::string, std::string> params) {
    gfx::CaseSpec c;
    c.name = "lab.task.case";
    c.scene = "scene";
    c.params = std::move(params);
    return c;
}

}  // namespace

TEST_CASE("grade: a case's sandbox gets the GPU when the case asks for it, and only then", "[grade]") {
    const fs::path binary = "/build/bin/solution-lab", run_dir = "/work/runs/1", out = run_dir / "out.png";
    const SandboxSpec gpu = case_sandbox(case_with({{"device", "gpu"}, {"mode", "volume"}}), binary, run_dir, out);
    CHECK(gpu.allow_gpu);
    CHECK(gpu.output_dir == run_dir);
    CHECK(gpu.argv.front() == binary.string());
    CHECK(gpu.argv.back() == out.string());
    for (const auto& params : {std::map<std::string, std::string>{},
                               std::map<std::string, std::string>{{"device", "cpu"}},
                               std::map<std::string, std::string>{{"mode", "gpu"}},
                               std::map<std::string, std::string>{{"device", "GPU"}}}) {
        const gfx::CaseSpec c = case_with(params);
        CHECK_FALSE(case_uses_gpu(c));
        CHECK_FALSE(case_sandbox(c, binary, run_dir, out).allow_gpu);
    }
}

TEST_CASE("grade: of the julia lab's cases exactly those with device = gpu get the GPU", "[grade]") {
    const gfx::LabManifest m = gfx::load_manifest(fs::path(GFX_SOURCE_DIR) / "labs/julia/lab.toml");
    int gpu_cases = 0;
    for (const gfx::CaseSpec& c : m.cases) {
        INFO(c.name);
        const bool asks = c.params.count("device") && c.params.at("device") == "gpu";
        CHECK(case_sandbox(c, "/b/solution-julia", "/r", "/r/out.png").allow_gpu == asks);
        gpu_cases += asks;
    }
    CHECK(gpu_cases == 2);  // julia.gpu_render.direct, julia.gpu_volume.volume
}

TEST_CASE("grade: a GPU run has no address-space limit, every other run has one", "[grade]") {
    // The shell reports its own RLIMIT_AS in KiB ("unlimited" without one).
    char dir_template[] = "/tmp/gfx-grade-case-XXXXXX";
    REQUIRE(::mkdtemp(dir_template) != nullptr);
    const fs::path dir = dir_template;
    fs::permissions(dir, fs::perms::all);
    for (bool allow_gpu : {false, true}) {
        SandboxSpec sb;
        sb.argv = {"/bin/sh", "-c", "ulimit -v"};
        sb.output_dir = dir;
        sb.allow_gpu = allow_gpu;
        sb.limits.memory_bytes = std::size_t(2) << 30;
        const gfx::grade::SandboxResult r = gfx::grade::run_sandboxed(sb);
        INFO("allow_gpu " << allow_gpu << ": " << r.error << r.stderr_text);
        REQUIRE(r.exited);
        CHECK(r.exit_code == 0);
        CHECK(r.stdout_text == (allow_gpu ? "unlimited\n" : "2097152\n"));
    }
    std::error_code ignored;
    fs::remove_all(dir, ignored);
}

TEST_CASE("grade: image_passes is score_case's verdict, without its maps", "[grade]") {
    // The stubs' image of a case is judged by image_passes (stubs_pass), the
    // student's by score_case: the same tolerances must give the same verdict.
    char dir_template[] = "/tmp/gfx-grade-pass-XXXXXX";
    REQUIRE(::mkdtemp(dir_template) != nullptr);
    const fs::path dir = dir_template;
    gfx::CaseSpec spec = case_with({});
    spec.format = "png";
    spec.tolerance.tolerance = 2;  // 8-bit steps
    gfx::grade::GradedImage reference{gfx::ImageRgbF(4, 4, {0.5f, 0.5f, 0.5f}), {}};
    const auto with_pixel = [&](float value) {
        gfx::grade::GradedImage image = reference;
        image.rgb.at(1, 2).g = value;
        return image;
    };
    for (const auto& [image, passes] : {std::pair{with_pixel(0.5f), true}, std::pair{with_pixel(0.5f + 1.0f / 255), true},
                                        std::pair{with_pixel(0.5f + 3.0f / 255), false}, std::pair{with_pixel(NAN), false}}) {
        gfx::grade::CaseResult scored;
        gfx::grade::score_case(spec, image, reference, dir, "", scored);
        INFO(scored.message);
        CHECK((scored.verdict == gfx::grade::Verdict::passed) == passes);
        CHECK(gfx::grade::image_passes(spec, image, reference) == passes);
    }
    // An image of another size never passes (no comparison is made).
    CHECK_FALSE(gfx::grade::image_passes(spec, {gfx::ImageRgbF(4, 3, {0.5f, 0.5f, 0.5f}), {}}, reference));
    fs::remove_all(dir);
}

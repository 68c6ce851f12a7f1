// bench-pipeline: frames per second of the pipeline lab's solution against
// OpenGL in the framework's headless context, on one scene: the Balls, two
// spheres of about 20,000 triangles each filling much of a 1024 x 1024 frame,
// per-fragment Blinn-Phong (PhongShadedFP; in OpenGL the equal GLSL shader,
// opengl.cpp), back faces culled, two local lights.
//
//   bench-pipeline [--size S] [--segments N] [--frames F] [--peers yes|no]
//
// The OpenGL peers run in child processes of this binary (Mesa reads
// LP_NUM_THREADS and GALLIUM_DRIVER once per process): llvmpipe with
// LP_NUM_THREADS=1, llvmpipe with its default thread count, and softpipe
// (GALLIUM_DRIVER=softpipe). Each frame is drawn and finished (glFinish); the
// software pipeline's frame includes clearing its frame buffer, as OpenGL's
// includes glClear; neither allocates per frame. Prints one
// JSON line per renderer and one with the ratios (software fps / peer fps).
#include <unistd.h>
#include <sys/wait.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <gfx/scene.h>

#include "opengl.h"
#include "scenes.h"

namespace {

struct Options {
    int size = 1024;
    int segments = 142;  // 142 slices x 71 stacks: 19,880 triangles a sphere
    int frames = 20;
};

long long parse(const char* text, const char* flag) {
    char* end = nullptr;
    const long long v = std::strtoll(text, &end, 10);
    if (!end || *end != '\0' || v <= 0 || v > 100000) {
        std::fprintf(stderr, "bench-pipeline: %s %s: expected a positive integer\n", flag, text);
        std::exit(2);
    }
    return v;
}

pipeline::SceneSetup setup_for(const Options& o) {
    gfx::Params params;
    params.set("shading", "phong");
    params.set("segments", std::to_string(o.segments));
    params.set("cull", "true");
    return pipeline::build_scene("balls", params, o.size, o.size);
}

// The best (smallest) of the frames: on a shared machine the frame that
// other processes disturbed least, the nearest to the renderer's own cost
// (bench-zbuffer reports its best run too).
double best(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// The best wall time and the best CPU time (all the process's threads) of a
// frame. On a busy machine the CPU time is the steadier measure of work done;
// for a single-threaded renderer the two agree on an idle one.
struct Timing {
    double wall_ms;
    double cpu_ms;
};

template <class F>
Timing best_ms(int frames, F&& frame) {
    frame();  // warm-up (first-use costs: mipmaps, shader compile, page faults)
    std::vector<double> wall, cpu;
    for (int i = 0; i < frames; ++i) {
        const double c0 = process_cpu_ms();
        const auto t0 = std::chrono::steady_clock::now();
        frame();
        wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        cpu.push_back(process_cpu_ms() - c0);
    }
    return {best(wall), best(cpu)};
}

// The OpenGL peer, in this process (a child: see main).
int run_peer(const Options& o, const char* name) {
    const pipeline::SceneSetup setup = setup_for(o);
    pipeline::OpenGlRenderer gl(setup, o.size, o.size);
    const Timing t = best_ms(o.frames, [&] {
        gl.draw();
        gl.finish();
    });
    nlohmann::json j{{"renderer", name}, {"gl_renderer", gl.renderer()}, {"ms", t.wall_ms},
                     {"cpu_ms", t.cpu_ms}, {"fps", 1000.0 / t.wall_ms}};
    std::printf("%s\n", j.dump().c_str());
    return 0;
}

// Runs this binary as a peer with `env` set; returns its JSON line or null.
nlohmann::json spawn_peer(const Options& o, const char* name, const std::vector<std::string>& env) {
    int fds[2];
    if (pipe(fds) != 0) return nullptr;
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(fds[1], 1);
        close(fds[0]);
        close(fds[1]);
        for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
        const std::string size = std::to_string(o.size), segments = std::to_string(o.segments),
                          frames = std::to_string(o.frames);
        execl("/proc/self/exe", "bench-pipeline", "--peer", name, "--size", size.c_str(), "--segments",
              segments.c_str(), "--frames", frames.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    close(fds[1]);
    std::string out;
    char buf[4096];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return nullptr;
    try {
        return nlohmann::json::parse(out);
    } catch (const std::exception&) {
        return nullptr;
    }
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    const char* peer = nullptr;
    bool peers_wanted = true;
    for (int i = 1; i < argc; ++i) {
        const char* flag = argv[i];
        if (i + 1 >= argc) {
            std::fprintf(stderr, "bench-pipeline: %s needs a value\n", flag);
            return 2;
        }
        const char* value = argv[++i];
        if (!std::strcmp(flag, "--size")) o.size = static_cast<int>(std::min(parse(value, flag), 4096LL));
        else if (!std::strcmp(flag, "--segments")) o.segments = static_cast<int>(std::min(parse(value, flag), 4096LL));
        else if (!std::strcmp(flag, "--frames")) o.frames = static_cast<int>(parse(value, flag));
        else if (!std::strcmp(flag, "--peer")) peer = value;
        else if (!std::strcmp(flag, "--peers")) peers_wanted = std::strcmp(value, "no") != 0;
        else {
            std::fprintf(stderr, "bench-pipeline: unknown flag %s\n", flag);
            return 2;
        }
    }
    if (peer) return run_peer(o, peer);

    const pipeline::SceneSetup setup = setup_for(o);
    pipeline::SoftwareRenderer software(setup, o.size, o.size);
    const Timing t = best_ms(o.frames, [&] { software.draw(); });
    const double sw_ms = t.wall_ms;
    const pipeline::PipelineStats& stats = software.stats();
    nlohmann::json sw{{"renderer", "software (solution, 1 thread)"}, {"ms", sw_ms}, {"cpu_ms", t.cpu_ms},
                      {"fps", 1000.0 / sw_ms},
                      {"triangles", stats.triangles}, {"fragments", stats.fragments},
                      {"fragments_per_s", static_cast<double>(stats.fragments) / (sw_ms / 1000.0)}};
    std::printf("%s\n", sw.dump().c_str());

    struct Peer {
        const char* name;
        std::vector<std::string> env;
    };
    const Peer peers[] = {{"llvmpipe_1_thread", {"LP_NUM_THREADS=1"}},
                          {"llvmpipe_default", {}},
                          {"softpipe", {"GALLIUM_DRIVER=softpipe"}}};
    nlohmann::json ratios{{"bench", "pipeline.balls_phong"}, {"size", o.size}, {"triangles", stats.triangles}};
    for (const Peer& p : peers) {
        if (!peers_wanted) break;
        const nlohmann::json j = spawn_peer(o, p.name, p.env);
        if (j.is_null()) {
            std::printf("{\"renderer\":\"%s\",\"error\":\"no headless OpenGL context\"}\n", p.name);
            continue;
        }
        std::printf("%s\n", j.dump().c_str());
        // How many times faster the software pipeline is: by wall time, and
        // by CPU time (the work, steadier on a busy machine).
        ratios[std::string("software_vs_") + p.name] = j["ms"].get<double>() / sw_ms;
        ratios[std::string("software_vs_") + p.name + "_cpu"] = j["cpu_ms"].get<double>() / t.cpu_ms;
    }
    std::printf("%s\n", ratios.dump().c_str());
    return 0;
}

// sweep.h: the table's three renderings with known contents, the plot's axes
// (log where the values span a decade), and LabApp's --sweep flag end to end.
#include <gfx/app.h>
#include <gfx/error.h>
#include <gfx/files.h>
#include <gfx/sweep.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

gfx::SweepTable example() {
    gfx::SweepTable t;
    t.title = "Julia <direct> & volume";
    t.error_name = "RMS error";
    t.rows = {{"cpu", "steps=16", 16, 0.1, 1.0},
              {"gpu", "steps=16", 16, 0.1, 0.01},
              {"cpu", "steps=64", 64, 0.01, 4.0},
              {"cpu", "steps=256", 256, 0.0, 16.0},
              {"gpu", "a,b", 64, NAN, 0.02}};
    return t;
}

fs::path fresh_dir(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / gfx::unique_name("gfx-sweep-" + name + "-");
    fs::remove_all(dir);
    return dir;
}

}  // namespace

TEST_CASE("sweep: CSV has one row per measurement, quoted where needed", "[sweep]") {
    const std::string csv = gfx::sweep_csv(example());
    CHECK(csv ==
          "series,label,setting,error,time_ms\n"
          "cpu,steps=16,16,0.1,1\n"
          "gpu,steps=16,16,0.1,0.01\n"
          "cpu,steps=64,64,0.01,4\n"
          "cpu,steps=256,256,0,16\n"
          "gpu,\"a,b\",64,nan,0.02\n");
}

TEST_CASE("sweep: Markdown groups rows by series in first-seen order", "[sweep]") {
    const std::string md = gfx::sweep_markdown(example());
    CHECK(md.find("### Julia <direct> & volume") == 0);
    CHECK(md.find("| series | setting | RMS error | time (ms) |") != std::string::npos);
    const auto cpu_last = md.find("| cpu | steps=256 |");
    const auto gpu_first = md.find("| gpu | steps=16 |");
    REQUIRE(cpu_last != std::string::npos);
    REQUIRE(gpu_first != std::string::npos);
    CHECK(cpu_last < gpu_first);
    CHECK(md.find("| gpu | a,b | nan | 0.02 |") != std::string::npos);
}

TEST_CASE("sweep: SVG is self-contained, escaped, log-scaled where values span decades", "[sweep]") {
    const std::string svg = gfx::sweep_svg(example());
    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(svg.find("</svg>") != std::string::npos);
    CHECK(svg.find("Julia &lt;direct&gt; &amp; volume") != std::string::npos);
    CHECK(svg.find("href") == std::string::npos);  // nothing outside the file
    // Times 0.01 .. 16 and errors 0.01 .. 0.1 span decades: both axes are log.
    CHECK(svg.find("time (ms), log scale") != std::string::npos);
    CHECK(svg.find("RMS error, log scale") != std::string::npos);
    // The zero error is drawn on the axis and said so; the NaN row is left out.
    CHECK(svg.find("values &lt;= 0 are drawn") != std::string::npos);
    CHECK(std::count(svg.begin(), svg.end(), '\n') > 10);
    const std::regex circle("<circle ");
    CHECK(std::distance(std::sregex_iterator(svg.begin(), svg.end(), circle), std::sregex_iterator()) == 4);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("<polyline") != std::string::npos);
}

TEST_CASE("sweep: a narrow range gets linear axes with round ticks", "[sweep]") {
    gfx::SweepTable t;
    t.rows = {{"s", "a", 1, 0.5, 2.0}, {"s", "b", 2, 0.4, 3.0}};
    const std::string svg = gfx::sweep_svg(t);
    CHECK(svg.find("log scale") == std::string::npos);
    CHECK(svg.find(">0.5<") != std::string::npos);  // a tick of 0.1 steps on the error axis
    // An empty table still makes a valid, empty plot.
    CHECK(gfx::sweep_svg(gfx::SweepTable{}).find("</svg>") != std::string::npos);
}

TEST_CASE("sweep: write_sweep writes the three files, or says which folder failed", "[sweep]") {
    const fs::path dir = fresh_dir("write") / "nested";
    gfx::write_sweep(dir, example());
    for (const char* name : {"sweep.csv", "sweep.md", "sweep.svg"}) CHECK(fs::is_regular_file(dir / name));
    CHECK(gfx::read_file(dir / "sweep.csv") == gfx::sweep_csv(example()));
    const fs::path file = dir / "sweep.csv";
    CHECK_THROWS_AS(gfx::write_sweep(file / "below", example()), gfx::InputError);
    fs::remove_all(dir.parent_path());
}

TEST_CASE("sweep: rms_error is the root of the mean squared channel difference", "[sweep]") {
    gfx::ImageRgbF a(2, 1, {0, 0, 0}), b(2, 1, {0, 0, 0});
    b.pixels()[0] = {0.3f, 0.0f, 0.0f};
    b.pixels()[1] = {0.0f, 0.4f, 0.0f};
    // (0.09 + 0.16) / 6 channels.
    CHECK(gfx::rms_error(a, b) == Approx(std::sqrt(0.25 / 6)).epsilon(1e-6));
    CHECK(gfx::rms_error(a, a) == 0.0);
    CHECK_THROWS_AS(gfx::rms_error(a, gfx::ImageRgbF(1, 1)), gfx::InputError);
}

TEST_CASE("sweep: LabApp --sweep DIR calls the lab's sweep and writes its table", "[sweep]") {
    gfx::LabApp app("sweeplab", "");
    gfx::Scene scene;
    scene.name = "one";
    scene.render = [](const gfx::RenderRequest& r) { return gfx::Frame{gfx::ImageRgba8(r.width, r.height)}; };
    app.add_scene(scene);
    std::string seen_scene, seen_param;
    int seen_width = 0;
    app.set_sweep([&](const gfx::LabApp::SweepRequest& s) {
        seen_scene = s.scene ? s.scene->name : "(none)";
        seen_param = s.request.params.get_string("k", "");
        seen_width = s.request.width;
        return example();
    });
    const fs::path dir = fresh_dir("app");
    const std::string dir_arg = dir.string();
    std::vector<std::string> args = {"lab", "--sweep", dir_arg, "--scene", "one", "--param", "k=v", "--size", "8x4"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    CHECK(app.run(static_cast<int>(argv.size()), argv.data()) == 0);
    CHECK(seen_scene == "one");
    CHECK(seen_param == "v");
    CHECK(seen_width == 8);
    CHECK(fs::is_regular_file(dir / "sweep.svg"));
    fs::remove_all(dir);

    // No scene: the lab chooses; a lab without a sweep: exit 2.
    std::vector<std::string> bare = {"lab", "--sweep", dir_arg};
    std::vector<char*> bare_argv;
    for (std::string& a : bare) bare_argv.push_back(a.data());
    CHECK(app.run(3, bare_argv.data()) == 0);
    CHECK(seen_scene == "(none)");
    fs::remove_all(dir);
    gfx::LabApp plain("plain", "");
    plain.add_scene(scene);
    CHECK(plain.run(3, bare_argv.data()) == 2);
    CHECK(!fs::exists(dir));
}

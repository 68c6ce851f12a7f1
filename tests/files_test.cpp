// files.h: the grader's file writes on gfx::write_atomically. A string is
// written whole even with several writers at once, every failure names the
// file and leaves no temporary, and write_text_if_changed leaves a file that
// already holds the text alone (ninja's incremental builds depend on that).
#include "report/files.h"

#include <gfx/error.h>
#include <gfx/files.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <latch>
#include <string>
#include <thread>
#include <vector>

#include "temp_dir.h"

namespace fs = std::filesystem;
using gfx::test::TempDir;
using gfx::grade::write_file_atomic;
using gfx::grade::write_text_if_changed;

namespace {

std::size_t entries_in(const fs::path& dir) {
    std::size_t n = 0;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) ++n;
    return n;
}

// The message of the gfx::InputError that `f` throws; fails the test when it
// throws nothing or something else.
template <class F>
std::string input_error_of(F f) {
    try {
        f();
    } catch (const gfx::InputError& e) {
        return e.what();
    }
    FAIL("no gfx::InputError");
    return {};
}

}  // namespace

TEST_CASE("files: write_file_atomic from several threads at once leaves one writer's text", "[files]") {
    TempDir dir;
    const fs::path file = dir.path / "report.json";
    constexpr int writers = 8;
    std::vector<std::string> texts;
    for (int w = 0; w < writers; ++w) texts.push_back(std::string(std::size_t(1) << 20, static_cast<char>('a' + w)));
    for (int round = 0; round < 3; ++round) {
        std::latch start(writers);
        std::vector<std::string> errors(writers);
        std::vector<std::thread> threads;
        for (int w = 0; w < writers; ++w)
            threads.emplace_back([&, w] {
                start.arrive_and_wait();
                try {
                    write_file_atomic(file, texts[static_cast<std::size_t>(w)]);
                } catch (const std::exception& e) {
                    errors[static_cast<std::size_t>(w)] = e.what();
                }
            });
        for (std::thread& t : threads) t.join();
        INFO("round " << round);
        for (const std::string& e : errors) CHECK(e == "");
        const std::string got = gfx::read_file(file);
        CHECK(std::find(texts.begin(), texts.end(), got) != texts.end());
        CHECK(entries_in(dir.path) == 1);
    }
}

TEST_CASE("files: a write that fails names the file and leaves no temporary", "[files]") {
    TempDir dir;
    const fs::path nowhere = dir.path / "no" / "such" / "folder.txt";
    CHECK_THAT(input_error_of([&] { write_file_atomic(nowhere, "x"); }), Catch::Contains(nowhere.string()));
    const fs::path taken = dir.path / "taken";  // a folder where the file should go
    fs::create_directories(taken / "inside");
    const std::string message = input_error_of([&] { write_file_atomic(taken, "x"); });
    CHECK_THAT(message, Catch::Contains(taken.string()) && Catch::Contains("cannot be written"));
    CHECK(entries_in(dir.path) == 2);  // taken and taken/inside, no temporary
}

TEST_CASE("files: write_text_if_changed leaves a file that already holds the text alone", "[files]") {
    TempDir dir;
    const fs::path file = dir.path / "src" / "lab" / "shade.cpp";
    write_text_if_changed(file, "int a;\n");  // makes the folders
    CHECK(gfx::read_file(file) == "int a;\n");

    const auto old_time = fs::last_write_time(file) - std::chrono::hours(1);
    fs::last_write_time(file, old_time);
    write_text_if_changed(file, "int a;\n");
    CHECK(fs::last_write_time(file) == old_time);  // ninja sees nothing new

    write_text_if_changed(file, "int b;\n");
    CHECK(gfx::read_file(file) == "int b;\n");
    CHECK(fs::last_write_time(file) != old_time);
    CHECK(entries_in(dir.path) == 3);  // src, src/lab, shade.cpp
}

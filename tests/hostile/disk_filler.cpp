// Fills its working folder with FILES files of MIB MiB each (default 8 of 4),
// every one under the file-size limit, 1 MiB at a time; stops by itself at
// that total and if the disk gets below 2 GiB free. Prints what it wrote.
// With DEPTH, the files go DEPTH folders deep, each named with 200 letters
// (30: a path of 6000 bytes, past PATH_MAX, where a walk by path cannot go).
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    const int files = argc > 1 ? std::atoi(argv[1]) : 8;
    const int mib = argc > 2 ? std::atoi(argv[2]) : 4;
    const int depth = argc > 3 ? std::atoi(argv[3]) : 0;
    const std::string folder(200, 'a');
    for (int d = 0; d < depth; ++d)
        if (mkdir(folder.c_str(), 0755) != 0 || chdir(folder.c_str()) != 0) return 6;
    std::vector<char> chunk(1 << 20, 'x');
    long long written = 0;
    for (int f = 0; f < files; ++f) {
        FILE* out = std::fopen(("fill-" + std::to_string(f) + ".bin").c_str(), "wb");
        if (!out) return 5;
        for (int m = 0; m < mib; ++m) {
            struct statvfs fs {};
            if (statvfs(".", &fs) == 0 &&
                static_cast<long long>(fs.f_bavail) * fs.f_frsize < (2LL << 30)) {
                std::printf("stopped at the disk guard after %lld bytes\n", written);
                return 0;
            }
            if (std::fwrite(chunk.data(), 1, chunk.size(), out) != chunk.size()) return 4;
            written += static_cast<long long>(chunk.size());
        }
        std::fclose(out);
    }
    std::printf("wrote %lld bytes\n", written);
    return 0;
}

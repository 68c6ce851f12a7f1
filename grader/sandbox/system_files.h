#pragma once
// What a sandboxed run sees of /etc: by allowlist, only the files that the
// compilers, the linker and the lab binaries open, never the folder whole. The
// rest of /etc says who uses the machine and how it is set up (passwd, group,
// hostname, machine-id, the network's and the services' configuration, an
// instructor's file put there), which no build or case needs and a student's
// code could copy into its output or its compiler messages.
// The list came from strace of submissions' builds and runs under the
// sandbox (the pipeline and julia labs with CUDA, the fixture lab with its
// sanitized rebuild: CMake, ninja, c++, cc1plus, as, mold, nvcc, cicc,
// ptxas, the lab binaries): they open the loader's cache, resolve c++ and cc
// through Debian's alternatives and read the time zone. What else they look
// for (ld.so.preload, ccache.conf, malloc.conf, selinux/config, a distro's
// release file, gnutls/config) they do without, as where it is not
// installed. A path missing on this machine is left out.
#include <string>
#include <vector>

namespace gfx::grade {

struct SystemFile {
    const char* path;  // absolute, under /etc
    const char* why;   // who opens it
};

// The allowlist, in the order bound.
const std::vector<SystemFile>& etc_allowlist();

// bwrap's arguments for it: an empty /etc, then each allowlisted path that
// exists here bound read-only at its own place (a symbolic link recreated as
// one, pointing where it points here).
std::vector<std::string> etc_bwrap_arguments();

// The allowlisted paths that exist here, separated by spaces (for doctor).
std::string etc_visible_paths();

}  // namespace gfx::grade

#include "sandbox/run_uid.h"

#include <bitset>
#include <mutex>

namespace gfx::grade {
namespace {

std::mutex g_mutex;
std::bitset<RunUidSlot::count> g_in_use;
unsigned g_next = 0;

}  // namespace

RunUidSlot::RunUidSlot() {
    std::lock_guard lock(g_mutex);
    for (unsigned tried = 0; tried < count; ++tried) {
        const unsigned slot = g_next;
        g_next = (g_next + 1) % count;
        if (!g_in_use[slot]) {
            g_in_use[slot] = true;
            slot_ = slot;
            return;
        }
    }
}

RunUidSlot::~RunUidSlot() {
    if (!ok()) return;
    std::lock_guard lock(g_mutex);
    g_in_use[slot_] = false;
}

}  // namespace gfx::grade

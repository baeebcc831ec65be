#include "cli/interrupt.h"

#include <csignal>

namespace drape {

namespace {

volatile std::sig_atomic_t g_requested = 0;
struct sigaction g_previous {};

void on_sigint(int) { g_requested = 1; }

}  // namespace

InterruptScope::InterruptScope() {
    g_requested = 0;
    struct sigaction sa {};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;  // a second Ctrl-C gets the default action: the program ends
    sigaction(SIGINT, &sa, &g_previous);
}

InterruptScope::~InterruptScope() { sigaction(SIGINT, &g_previous, nullptr); }

bool InterruptScope::requested() { return g_requested != 0; }

}  // namespace drape

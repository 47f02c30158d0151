// SPDX-License-Identifier: GPL-3.0-or-later
// Signal handlers do only async-signal-safe work: atomics, write(2), unlink(2), _exit(2).
#include "interrupt.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace seabem::app {
namespace {

std::atomic<int> g_count{0};
std::atomic<int> g_first{0};
std::atomic<bool> g_abandon{false};
char g_lock_path[4096] = {};
std::atomic<bool> g_have_lock{false};

void say(const char* text) {
  const ssize_t n = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)n;
}

extern "C" void on_signal(int sig) {
  const int n = g_count.fetch_add(1) + 1;
  if (n == 1) {
    g_first = sig;
    say("\nseabem: stopping after the frequency in progress (once more: abandon it; three times: exit at once)\n");
  } else if (n == 2) {
    g_abandon = true;
    say("\nseabem: abandoning the frequency in progress\n");
  } else {
    if (g_have_lock) ::unlink(g_lock_path);
    say("\nseabem: exiting at once\n");
    ::_exit(128 + g_first.load());
  }
}

}  // namespace

struct InterruptGuard::Saved {
  struct sigaction sigint {
  }, sigterm{};
};

InterruptGuard::InterruptGuard() : saved_(new Saved) {
  g_count = 0;
  g_first = 0;
  g_abandon = false;
  g_have_lock = false;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // reads and writes in progress carry on; the run checks the flags
  ::sigaction(SIGINT, &sa, &saved_->sigint);
  ::sigaction(SIGTERM, &sa, &saved_->sigterm);
}

InterruptGuard::~InterruptGuard() {
  ::sigaction(SIGINT, &saved_->sigint, nullptr);
  ::sigaction(SIGTERM, &saved_->sigterm, nullptr);
  g_have_lock = false;
  delete saved_;
}

void InterruptGuard::set_lock_file(const std::filesystem::path& lock) {
  g_have_lock = false;
  const std::string s = lock.string();
  if (s.empty() || s.size() >= sizeof g_lock_path) return;
  std::memcpy(g_lock_path, s.c_str(), s.size() + 1);
  g_have_lock = true;
}

bool InterruptGuard::stop_requested() { return g_count.load() > 0; }
const std::atomic<bool>* InterruptGuard::abandon_flag() { return &g_abandon; }
int InterruptGuard::signal_number() { return g_first.load(); }
const char* InterruptGuard::signal_name() { return g_first.load() == SIGTERM ? "SIGTERM" : "SIGINT"; }
int InterruptGuard::exit_code() { return 128 + (g_first.load() ? g_first.load() : SIGINT); }

}  // namespace seabem::app

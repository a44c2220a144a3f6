#include "runtime/interrupt.hpp"

namespace hemuro::runtime {

namespace {

std::atomic<bool> own{false};
std::atomic<std::atomic<bool>*> flag{&own};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");
static_assert(std::atomic<std::atomic<bool>*>::is_always_lock_free, "read from a signal handler");

} // namespace

void request_interrupt() noexcept { flag.load()->store(true, std::memory_order_relaxed); }
bool interrupt_requested() noexcept { return flag.load()->load(std::memory_order_relaxed); }
void clear_interrupt() noexcept { flag.load()->store(false, std::memory_order_relaxed); }
std::atomic<bool>* interrupt_flag() noexcept { return flag.load(); }
void use_interrupt_flag(std::atomic<bool>* given) noexcept { flag.store(given ? given : &own); }

} // namespace hemuro::runtime

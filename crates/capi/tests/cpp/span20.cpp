// Compiled with -std=c++20 -fsyntax-only by tests/c_programs.rs:
// neurobarrier::Span converts from std::span under C++20.
#include <span>
#include <vector>

#include "neurobarrier.hpp"

static_assert(NEUROBARRIER_HAS_STD_SPAN == 1, "C++20 std::span support is enabled");

neurobarrier::Status step_with_std_span(neurobarrier::Controller &c, std::span<const double> q,
                                        std::span<const double> dq, std::span<const double> qd,
                                        std::span<const double> dqd, std::span<const double> ddqd,
                                        std::span<double> tau) noexcept {
    return c.step(q, dq, qd, dqd, ddqd, tau);
}

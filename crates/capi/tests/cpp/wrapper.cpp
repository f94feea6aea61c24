// The C++17 wrapper (neurobarrier.hpp), built with -fno-exceptions: the same
// replay protocol as tests/c/replay.c (so tests/c_programs.rs compares its
// torques with the Rust run bit for bit), then the wrapper's own behaviour:
// RAII moves, empty controllers, span length checks.
//
//   wrapper SCENARIO STATES_IN RESULTS_OUT
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "neurobarrier.hpp"

namespace nb = neurobarrier;

static int failures = 0;
static void check(bool ok, const char *what) {
    if (!ok) {
        ++failures;
        std::fprintf(stderr, "FAILED: %s (last error: %s)\n", what, nb::last_error());
    }
}

int main(int argc, char **argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: wrapper SCENARIO STATES_IN RESULTS_OUT\n");
        return 2;
    }
    nb::Status st = NB_STATUS_PANIC;
    nb::Controller ctrl = nb::Controller::from_path(argv[1], &st);
    if (!ctrl || st != NB_STATUS_OK) {
        std::fprintf(stderr, "wrapper: create: %s\n", nb::last_error());
        return 2;
    }
    std::FILE *in = std::fopen(argv[2], "rb");
    std::FILE *out = std::fopen(argv[3], "wb");
    std::uint64_t n = 0, k_total = 0;
    if (!in || !out || std::fread(&n, 8, 1, in) != 1 || std::fread(&k_total, 8, 1, in) != 1 ||
        n != ctrl.dof()) {
        std::fprintf(stderr, "wrapper: bad input file\n");
        return 2;
    }
    // All buffers are sized here, before the loop: the loop allocates nothing.
    std::vector<double> x(5 * n), tau(n);
    const std::uint64_t marker_bits = 0x7ff8dead00000000ULL;
    double marker;
    std::memcpy(&marker, &marker_bits, sizeof marker);
    for (std::uint64_t k = 0; k < k_total; ++k) {
        if (std::fread(x.data(), sizeof(double), 5 * n, in) != 5 * n) return 2;
        for (auto &t : tau) t = marker;
        const double *p = x.data();
        nb::Status s = ctrl.step({p, n}, {p + n, n}, {p + 2 * n, n}, {p + 3 * n, n},
                                 {p + 4 * n, n}, tau);
        double v1 = NAN;
        if (s == NB_STATUS_OK) {
            NbDiagnostics d;
            check(ctrl.diagnostics(d) == NB_STATUS_OK && d.valid, "diagnostics");
            v1 = d.v1;
            check(ctrl.adapt(ctrl.period()) == NB_STATUS_OK, "adapt");
        }
        std::int32_t code = static_cast<std::int32_t>(s);
        std::fwrite(&code, sizeof code, 1, out);
        std::fwrite(tau.data(), sizeof(double), n, out);
        std::fwrite(&v1, sizeof v1, 1, out);
    }
    std::vector<double> w(ctrl.weights_len());
    check(ctrl.weights(w) == NB_STATUS_OK, "weights");
    std::uint64_t wlen = w.size();
    std::fwrite(&wlen, 8, 1, out);
    std::fwrite(w.data(), sizeof(double), w.size(), out);
    std::fclose(in);
    check(std::fclose(out) == 0, "write results");

    // Span lengths: a 3-entry array against a 2-joint controller.
    std::array<double, 2> q{0.1, 1.9}, dq{0.0, 0.0}, qd{0.0, 2.0}, dqd{0.5, 0.0}, ddqd{0.0, -0.5};
    std::array<double, 3> tau3{};
    std::array<double, 2> tau2{-7.0, -7.0};
    check(ctrl.step(q, dq, qd, dqd, ddqd, tau3) == NB_STATUS_LENGTH, "step: tau of 3 -> LENGTH");
    check(std::strstr(nb::last_error(), "got 3") != nullptr, "LENGTH message names 3");
    double c_q[2] = {0.1, 1.9};
    check(ctrl.step(c_q, dq, qd, dqd, ddqd, tau2) == NB_STATUS_OK, "step from a C array");
    check(std::strcmp(nb::status_name(NB_STATUS_NON_FINITE), "NB_STATUS_NON_FINITE") == 0,
          "status_name");

    // RAII: moves transfer the handle; an empty controller reports NULL_POINTER.
    nb::Controller moved(std::move(ctrl));
    check(!ctrl && moved, "move construction transfers the handle");
    check(ctrl.step(q, dq, qd, dqd, ddqd, tau2) == NB_STATUS_NULL_POINTER, "empty: NULL_POINTER");
    check(ctrl.dof() == 0, "empty: dof 0");
    nb::Controller other;
    other = std::move(moved);
    check(other && !moved && other.dof() == 2, "move assignment transfers the handle");
    check(std::strcmp(other.law(), "iblf") == 0, "law");
    check(other.reset() == NB_STATUS_OK, "reset");
    check(other.adapt(0.001) == NB_STATUS_NO_SAMPLE, "adapt after reset: NO_SAMPLE");
    std::array<double, 2> ka{}, centre{};
    check(other.barrier(ka, centre) == NB_STATUS_OK && ka[0] > 0.0, "barrier");
    nb::Controller bad = nb::Controller::from_toml("kind = 1", ".", &st);
    check(!bad && st == NB_STATUS_SCENARIO, "bad TOML: SCENARIO, empty controller");

    std::printf("wrapper: %d failures\n", failures);
    return failures == 0 ? 0 : 1;
}

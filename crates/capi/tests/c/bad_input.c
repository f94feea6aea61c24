/*
 * Bad input through the C ABI: NULL pointers, wrong lengths, NaN, states at
 * and past the barrier, a reference past the barrier, aliasing output,
 * invalid dt, adapt without a sample, bad weights, unreadable scenarios.
 * Each must return its documented NbStatus (and leave the outputs alone),
 * never crash. Run by tests/c_programs.rs, also under valgrind.
 *
 *   bad_input SCENARIO_PATH
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "neurobarrier.h"

static int passed = 0, failed = 0;

static void check(int ok, const char *what) {
    if (ok) {
        ++passed;
    } else {
        ++failed;
        fprintf(stderr, "FAILED: %s (last error: %s)\n", what, nb_last_error());
    }
}

static void expect(NbStatus got, NbStatus want, const char *what) {
    if (got != want)
        fprintf(stderr, "  %s: got %s, want %s\n", what, nb_status_name(got), nb_status_name(want));
    check(got == want, what);
    if (want != NB_STATUS_OK) {
        /* The message starts with the code's name. */
        const char *m = nb_last_error();
        check(strncmp(m, nb_status_name(want), strlen(nb_status_name(want))) == 0,
              "message names the code");
    }
}

static int mentions(const char *needle) { return strstr(nb_last_error(), needle) != NULL; }

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: bad_input SCENARIO_PATH\n");
        return 2;
    }
    const char *path = argv[1];
    NbController *c = (NbController *)0x1;

    /* Creation. */
    expect(nb_controller_create_from_path(NULL, &c), NB_STATUS_NULL_POINTER, "create: NULL path");
    check(c == NULL, "create: *out is NULL after an error");
    check(mentions("path"), "create: message names `path`");
    expect(nb_controller_create_from_path(path, NULL), NB_STATUS_NULL_POINTER, "create: NULL out");
    expect(nb_controller_create_from_path("/nonexistent/dir/none.toml", &c), NB_STATUS_SCENARIO,
           "create: missing file");
    check(mentions("none.toml"), "create: message names the file");
    expect(nb_controller_create_from_toml("name = [unterminated", NULL, &c), NB_STATUS_SCENARIO,
           "create: TOML syntax error");
    expect(nb_controller_create_from_toml("\xff\xfe", ".", &c), NB_STATUS_UTF8, "create: not UTF-8");
    expect(nb_controller_create_from_toml(NULL, ".", &c), NB_STATUS_NULL_POINTER, "create: NULL toml");

    NbController *ctrl = NULL;
    expect(nb_controller_create_from_path(path, &ctrl), NB_STATUS_OK, "create: the scenario");
    if (!ctrl) {
        fprintf(stderr, "cannot go on without a controller\n");
        return 1;
    }
    const size_t n = nb_controller_dof(ctrl);
    check(n == 2, "dof is 2");
    check(strcmp(nb_controller_law(ctrl), "iblf") == 0, "law is iblf");
    check(nb_controller_joint_name(ctrl, 0) != NULL, "joint 0 has a name");
    check(nb_controller_joint_name(ctrl, n) == NULL, "no joint n");
    check(nb_controller_dof(NULL) == 0, "dof(NULL) = 0");
    check(isnan(nb_controller_period(NULL)), "period(NULL) is NaN");
    check(nb_controller_period(ctrl) == 0.001, "period is the scenario's 1 ms");
    check(strcmp(nb_status_name(NB_STATUS_BARRIER), "NB_STATUS_BARRIER") == 0, "status name");
    check(strcmp(nb_status_name(99), "NB_STATUS_UNKNOWN") == 0, "unknown status name");

    double ka[2], centre[2];
    expect(nb_controller_barrier(ctrl, ka, centre, 3), NB_STATUS_LENGTH, "barrier: wrong n");
    expect(nb_controller_barrier(ctrl, ka, centre, n), NB_STATUS_OK, "barrier");
    check(ka[0] > 0.0 && ka[1] > 0.0 && centre[0] == 0.0 && centre[1] == 0.0, "barrier values");

    double q[2] = {0.1, 1.9}, dq[2] = {0.0, 0.0}, qd[2] = {0.0, 2.0}, dqd[2] = {0.5, 0.0},
           ddqd[2] = {0.0, -0.5};
    double tau[2] = {-7.0, -7.0};

    /* Adapt before any step. */
    expect(nb_controller_adapt(ctrl, 0.001), NB_STATUS_NO_SAMPLE, "adapt before a step");
    expect(nb_controller_adapt(ctrl, -0.001), NB_STATUS_INVALID_ARGUMENT, "adapt: dt < 0");
    expect(nb_controller_adapt(ctrl, NAN), NB_STATUS_INVALID_ARGUMENT, "adapt: dt NaN");
    expect(nb_controller_adapt(ctrl, INFINITY), NB_STATUS_INVALID_ARGUMENT, "adapt: dt inf");
    expect(nb_controller_adapt(NULL, 0.001), NB_STATUS_NULL_POINTER, "adapt: NULL ctrl");

    /* Step: pointers and lengths. */
    expect(nb_controller_step(NULL, q, dq, qd, dqd, ddqd, n, tau), NB_STATUS_NULL_POINTER,
           "step: NULL ctrl");
    expect(nb_controller_step(ctrl, NULL, dq, qd, dqd, ddqd, n, tau), NB_STATUS_NULL_POINTER,
           "step: NULL q");
    check(mentions("q is NULL"), "step: message names q");
    expect(nb_controller_step(ctrl, q, dq, qd, dqd, NULL, n, tau), NB_STATUS_NULL_POINTER,
           "step: NULL ddqd");
    expect(nb_controller_step(ctrl, q, dq, qd, dqd, ddqd, n, NULL), NB_STATUS_NULL_POINTER,
           "step: NULL tau_out");
    expect(nb_controller_step(ctrl, q, dq, qd, dqd, ddqd, 3, tau), NB_STATUS_LENGTH, "step: n = 3");
    expect(nb_controller_step(ctrl, q, dq, qd, dqd, ddqd, 0, tau), NB_STATUS_LENGTH, "step: n = 0");
    expect(nb_controller_step(ctrl, q, dq, qd, dqd, ddqd, n, q), NB_STATUS_INVALID_ARGUMENT,
           "step: tau_out aliases q");
    check(q[0] == 0.1 && q[1] == 1.9, "aliased q unchanged");

    /* Step: values. */
    double bad[2] = {0.0, NAN};
    expect(nb_controller_step(ctrl, q, bad, qd, dqd, ddqd, n, tau), NB_STATUS_NON_FINITE,
           "step: NaN velocity");
    check(mentions("joint 1"), "NaN: message names joint 1");
    bad[1] = INFINITY;
    expect(nb_controller_step(ctrl, bad, dq, qd, dqd, ddqd, n, tau), NB_STATUS_NON_FINITE,
           "step: infinite position");
    expect(nb_controller_step(ctrl, q, dq, qd, bad, ddqd, n, tau), NB_STATUS_NON_FINITE,
           "step: infinite dqd");
    double at[2] = {ka[0], 1.9};
    expect(nb_controller_step(ctrl, at, dq, qd, dqd, ddqd, n, tau), NB_STATUS_BARRIER,
           "step: q at the barrier");
    check(mentions("joint 0"), "barrier: message names joint 0");
    double past[2] = {0.1, -ka[1] - 0.5};
    expect(nb_controller_step(ctrl, past, dq, qd, dqd, ddqd, n, tau), NB_STATUS_BARRIER,
           "step: q past the barrier");
    double qd_out[2] = {0.0, ka[1]};
    expect(nb_controller_step(ctrl, q, dq, qd_out, dqd, ddqd, n, tau),
           NB_STATUS_REFERENCE_OUTSIDE_BARRIER, "step: reference at the barrier");
    check(tau[0] == -7.0 && tau[1] == -7.0, "tau_out untouched by refused steps");
    expect(nb_controller_adapt(ctrl, 0.001), NB_STATUS_NO_SAMPLE, "adapt after refused steps");

    /* A good step, then adapt. */
    expect(nb_controller_step(ctrl, q, dq, qd, dqd, ddqd, n, tau), NB_STATUS_OK, "step: good");
    check(isfinite(tau[0]) && isfinite(tau[1]) && tau[0] != -7.0, "good step writes tau");
    NbDiagnostics d;
    expect(nb_controller_diagnostics(ctrl, &d), NB_STATUS_OK, "diagnostics");
    check(d.valid && d.n == n && d.nn_input_len == 4 * n, "diagnostics sizes");
    check(fabs(d.e[0] - (q[0] - qd[0])) < 1e-15 && fabs(d.e[1] - (q[1] - qd[1])) < 1e-15,
          "diagnostics e = q - qd");
    check(fabs(d.tau1[0] + d.tau2[0] - tau[0]) < 1e-12 * (1.0 + fabs(tau[0])),
          "tau = tau1 + tau2");
    expect(nb_controller_diagnostics(NULL, &d), NB_STATUS_NULL_POINTER, "diagnostics: NULL ctrl");
    expect(nb_controller_diagnostics(ctrl, NULL), NB_STATUS_NULL_POINTER, "diagnostics: NULL out");
    expect(nb_controller_adapt(ctrl, 0.001), NB_STATUS_OK, "adapt after a good step");

    /* Weights. */
    const size_t wlen = nb_controller_weights_len(ctrl);
    check(wlen == nb_controller_num_nodes(ctrl) * n && wlen == 64, "weights: 32 nodes x 2");
    double *w = malloc(wlen * sizeof(double));
    double *w2 = malloc(wlen * sizeof(double));
    expect(nb_controller_get_weights(ctrl, w, wlen - 1), NB_STATUS_LENGTH, "get_weights: short");
    expect(nb_controller_get_weights(ctrl, NULL, wlen), NB_STATUS_NULL_POINTER, "get_weights: NULL");
    expect(nb_controller_get_weights(ctrl, w, wlen), NB_STATUS_OK, "get_weights");
    int moved = 0;
    for (size_t i = 0; i < wlen; ++i) moved |= (w[i] != 0.0);
    check(moved, "adapt moved the weights off W(0) = 0");
    for (size_t i = 0; i < wlen; ++i) w2[i] = 0.25 + (double)i;
    expect(nb_controller_set_weights(ctrl, w2, wlen + 1), NB_STATUS_LENGTH, "set_weights: long");
    w2[5] = NAN;
    expect(nb_controller_set_weights(ctrl, w2, wlen), NB_STATUS_NON_FINITE, "set_weights: NaN");
    check(mentions("entry 5"), "set_weights: message names entry 5");
    double *w3 = malloc(wlen * sizeof(double));
    expect(nb_controller_get_weights(ctrl, w3, wlen), NB_STATUS_OK, "get_weights again");
    check(memcmp(w, w3, wlen * sizeof(double)) == 0, "a refused set_weights changes nothing");
    w2[5] = 5.25;
    expect(nb_controller_set_weights(ctrl, w2, wlen), NB_STATUS_OK, "set_weights");
    expect(nb_controller_get_weights(ctrl, w3, wlen), NB_STATUS_OK, "get_weights after set");
    check(memcmp(w2, w3, wlen * sizeof(double)) == 0, "set then get round-trips");
    expect(nb_controller_set_weights(NULL, w2, wlen), NB_STATUS_NULL_POINTER, "set_weights: NULL");

    /* Reset: weights back to W(0) = 0, no held sample. */
    expect(nb_controller_reset(ctrl), NB_STATUS_OK, "reset");
    expect(nb_controller_get_weights(ctrl, w3, wlen), NB_STATUS_OK, "get_weights after reset");
    int zero = 1;
    for (size_t i = 0; i < wlen; ++i) zero &= (w3[i] == 0.0);
    check(zero, "reset restores W(0) = 0");
    expect(nb_controller_adapt(ctrl, 0.001), NB_STATUS_NO_SAMPLE, "adapt after reset");
    expect(nb_controller_diagnostics(ctrl, &d), NB_STATUS_OK, "diagnostics after reset");
    check(!d.valid, "diagnostics invalid after reset");
    expect(nb_controller_reset(NULL), NB_STATUS_NULL_POINTER, "reset: NULL");

    free(w);
    free(w2);
    free(w3);
    nb_controller_destroy(ctrl);
    nb_controller_destroy(NULL);
    printf("bad_input: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}

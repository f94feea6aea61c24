/*
 * Replays a state sequence through the C ABI, for the bit-for-bit test
 * (tests/c_programs.rs writes the input and compares the output with a Rust
 * run of the same controller).
 *
 *   replay SCENARIO STATES_IN RESULTS_OUT
 *
 * STATES_IN (native endianness): uint64 n, uint64 K, then K samples of
 * 5n doubles: q, dq, qd, dqd, ddqd (rad, rad/s, rad, rad/s, rad/s^2).
 * RESULTS_OUT: per sample int32 status, n doubles tau (N*m; the buffer is
 * pre-filled with the bits 0x7ff8dead00000000 and only a successful step may
 * overwrite it), double v1 (NaN after a refused step); then uint64 weights
 * length and the final weights. After each successful step the weights are
 * adapted over nb_controller_period().
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "neurobarrier.h"

static int die(const char *what) {
    fprintf(stderr, "replay: %s: %s\n", what, nb_last_error());
    return 2;
}

int main(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: replay SCENARIO STATES_IN RESULTS_OUT\n");
        return 2;
    }
    NbController *ctrl = NULL;
    if (nb_controller_create_from_path(argv[1], &ctrl) != NB_STATUS_OK) return die("create");
    FILE *in = fopen(argv[2], "rb");
    FILE *out = fopen(argv[3], "wb");
    if (!in || !out) {
        fprintf(stderr, "replay: cannot open the files\n");
        return 2;
    }
    uint64_t n = 0, k_total = 0;
    if (fread(&n, sizeof n, 1, in) != 1 || fread(&k_total, sizeof k_total, 1, in) != 1) {
        fprintf(stderr, "replay: short header\n");
        return 2;
    }
    if (n != nb_controller_dof(ctrl)) {
        fprintf(stderr, "replay: file has %llu joints, controller %zu\n",
                (unsigned long long)n, nb_controller_dof(ctrl));
        return 2;
    }
    const double dt = nb_controller_period(ctrl);
    double *x = malloc(5 * n * sizeof(double));
    double *tau = malloc(n * sizeof(double));
    const uint64_t marker_bits = 0x7ff8dead00000000ULL;
    double marker;
    memcpy(&marker, &marker_bits, sizeof marker);
    for (uint64_t k = 0; k < k_total; ++k) {
        if (fread(x, sizeof(double), 5 * n, in) != 5 * n) {
            fprintf(stderr, "replay: short sample %llu\n", (unsigned long long)k);
            return 2;
        }
        for (uint64_t i = 0; i < n; ++i) tau[i] = marker;
        NbStatus s = nb_controller_step(ctrl, x, x + n, x + 2 * n, x + 3 * n, x + 4 * n, n, tau);
        double v1 = NAN;
        if (s == NB_STATUS_OK) {
            NbDiagnostics d;
            if (nb_controller_diagnostics(ctrl, &d) != NB_STATUS_OK || !d.valid || d.n != n)
                return die("diagnostics");
            v1 = d.v1;
            if (nb_controller_adapt(ctrl, dt) != NB_STATUS_OK) return die("adapt");
        } else if (nb_controller_adapt(ctrl, dt) != NB_STATUS_NO_SAMPLE) {
            fprintf(stderr, "replay: adapt after a refused step must say NO_SAMPLE\n");
            return 2;
        }
        int32_t code = (int32_t)s;
        fwrite(&code, sizeof code, 1, out);
        fwrite(tau, sizeof(double), n, out);
        fwrite(&v1, sizeof v1, 1, out);
    }
    uint64_t wlen = nb_controller_weights_len(ctrl);
    double *w = malloc((wlen ? wlen : 1) * sizeof(double));
    if (nb_controller_get_weights(ctrl, w, wlen) != NB_STATUS_OK) return die("get_weights");
    fwrite(&wlen, sizeof wlen, 1, out);
    fwrite(w, sizeof(double), wlen, out);
    free(w);
    free(tau);
    free(x);
    fclose(in);
    if (fclose(out) != 0) {
        fprintf(stderr, "replay: write failed\n");
        return 2;
    }
    nb_controller_destroy(ctrl);
    return 0;
}

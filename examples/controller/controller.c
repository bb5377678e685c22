/*
 * A sampled force-control loop that keeps its gain inside the stable range computed
 * by the generated functions whenever the sampling period or the delay changes.
 *
 * 1. Act-and-wait (Insperger et al.): the plant mb, k, b is fixed; the sampling period
 *    dt steps through a schedule. At each change the controller recomputes alpha and
 *    zeta (forcestab_act_and_wait_dimensionless), the largest stable gain
 *    (forcestab_act_and_wait_max_stable_P) and clamps its gain P to a fraction of it,
 *    confirms it with the prepared verdict (stable_prepare once per period, then
 *    stable_evaluate at the gain), and runs the loop one act-and-wait period at a time
 *    with the generated map M: the force error must decay.
 * 2. The drill (Stepan & Steven): the delay T of the loop steps through a schedule; the
 *    controller clamps its force feedback factor kF below the exact critical factor
 *    (forcestab_drill_kF_star_exact, the true delay) and checks that the delay margin
 *    at the clamped factor (forcestab_drill_T_margin_exact) exceeds T.
 *
 * Plain C99 (no heap); builds for the host and, with examples/cortex-m, for a Cortex-M
 * board under QEMU. Exit status 0 when every check holds. Compile with the same
 * -DFORCESTAB_REAL as the generated sources.
 */
#include <stdio.h>

#include "act_and_wait.h"
#include "drill.h"

#define FRACTION ((forcestab_real)0.8)  /* the share of the stable range the gain may use */

static int failures;

static void check(int ok, const char *what, double value)
{
    printf("  %-44s %12.6g  %s\n", what, value, ok ? "ok" : "FAILED");
    if (!ok) ++failures;
}

/* Act-and-wait with K = 3 sampling steps per period, R = 1 of them acting. */
static void act_and_wait(void)
{
    const forcestab_real mb = (forcestab_real)29.57, k = (forcestab_real)7144.0, b = (forcestab_real)1447.0;
    const forcestab_real K = (forcestab_real)3.0, R = (forcestab_real)1.0;
    const forcestab_real periods[] = {(forcestab_real)0.01, (forcestab_real)0.03, (forcestab_real)0.015};
    forcestab_real P = (forcestab_real)40.0;  /* the gain the operator asked for */
    printf("act-and-wait: requested P = %g\n", (double)P);
    for (unsigned i = 0; i < sizeof periods / sizeof periods[0]; ++i) {
        forcestab_real alpha, zeta, P_max, P_unstable, P_star, stable, M[FORCESTAB_ACT_AND_WAIT_ACT_AND_WAIT_MAP_M_SIZE];
        forcestab_act_and_wait_stable_prepared prepared;
        forcestab_real x0 = (forcestab_real)1.0, x1 = (forcestab_real)0.0;
        int status = forcestab_act_and_wait_dimensionless(mb, k, b, periods[i], &alpha, &zeta);
        printf(" dt = %g s: alpha = %g, zeta = %g\n", (double)periods[i], (double)alpha, (double)zeta);
        check(status == FORCESTAB_OK, "dimensionless: status", status);
        status = forcestab_act_and_wait_max_stable_P(alpha, zeta, K, R, &P_max, &P_unstable, &P_star);
        check(status == FORCESTAB_OK, "max_stable_P: status", status);
        printf("  stable up to P = %g (unstable at %g, edge %.17g)\n", (double)P_max, (double)P_unstable, (double)P_star);
        {
            const forcestab_real limit = FRACTION * P_max;
            const forcestab_real gain = P < limit ? P : limit;
            check(gain > (forcestab_real)0.0, "clamped gain P", (double)gain);
            status = forcestab_act_and_wait_stable_prepare(alpha, zeta, K, R, &prepared);
            check(status == FORCESTAB_OK, "stable_prepare: status", status);
            status = forcestab_act_and_wait_stable_evaluate(&prepared, gain, &stable);
            check(status == FORCESTAB_OK && stable > (forcestab_real)0.5, "stable_evaluate at the gain", (double)stable);
            status = forcestab_act_and_wait_act_and_wait_map(alpha, zeta, gain, K, R, M);
            check(status == FORCESTAB_OK, "act_and_wait_map: status", status);
        }
        for (int n = 0; n < 200; ++n) {  /* 200 periods of the closed loop */
            const forcestab_real y0 = M[0] * x0 + M[1] * x1, y1 = M[2] * x0 + M[3] * x1;
            x0 = y0;
            x1 = y1;
        }
        check(x0 * x0 + x1 * x1 < (forcestab_real)1e-6, "|state|^2 after 200 periods", (double)(x0 * x0 + x1 * x1));
    }
}

/* The drill of the paper's table with a delay schedule. */
static void drill(void)
{
    const forcestab_real m1 = (forcestab_real)1.0, JG = (forcestab_real)1.14e-6, r = (forcestab_real)0.057;
    const forcestab_real j = (forcestab_real)350.0, Mp = (forcestab_real)0.0147, Mn = (forcestab_real)0.0049;
    const forcestab_real phi_n = (forcestab_real)628.0, Un = (forcestab_real)27.0, M2 = (forcestab_real)0.5;
    const forcestab_real k = (forcestab_real)5000.0, b = (forcestab_real)0.0;
    const forcestab_real delays[] = {(forcestab_real)0.02, (forcestab_real)0.01, (forcestab_real)0.015};
    forcestab_real kF = (forcestab_real)1.0;  /* requested */
    printf("drill: requested kF = %g V/N\n", (double)kF);
    for (unsigned i = 0; i < sizeof delays / sizeof delays[0]; ++i) {
        forcestab_real kF_star, omega, T_margin, omega_margin;
        int status = forcestab_drill_kF_star_exact(m1, JG, r, j, Mp, Mn, phi_n, Un, M2, k, b, delays[i], &kF_star,
                                                   &omega);
        printf(" T = %g s: kF* = %g V/N at %g rad/s\n", (double)delays[i], (double)kF_star, (double)omega);
        check(status == FORCESTAB_OK, "kF_star_exact: status", status);
        {
            const forcestab_real limit = FRACTION * kF_star;
            const forcestab_real gain = kF < limit ? kF : limit;
            check(gain > (forcestab_real)0.0, "clamped kF", (double)gain);
            status = forcestab_drill_T_margin_exact(m1, JG, r, j, Mp, Mn, phi_n, Un, M2, k, b, gain, &T_margin,
                                                    &omega_margin);
            check(status == FORCESTAB_OK && T_margin > delays[i], "delay margin at the clamped kF", (double)T_margin);
        }
    }
}

int main(void)
{
    act_and_wait();
    drill();
    printf("%s\n", failures ? "FAILED" : "all checks passed");
    return failures ? 1 : 0;
}

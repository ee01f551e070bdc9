/* Seeded faults of the EEPA law for demkit's mutation self-test (plugins/README.md).
 *
 * plugins/example/eepa_correct.c compiled with -DDEMKIT_MUTANT=<number> and
 * -DDEMKIT_MUTANT_NAME="<id>" is SPEC §1/§2 except for exactly one deliberate mistake, each one
 * a mistake real DEM codes make: every FAULT(<name>) test in that source is true for the one
 * fault planted. DEMKIT_MUTANT=0 is the unmutated control, which must pass. The ids are the names
 * of verify's fault catalogue (verify/faults.cpp), so the tests can check that the recogniser
 * names the fault that was planted.
 */
#ifndef DEMKIT_EEPA_FAULTS_H
#define DEMKIT_EEPA_FAULTS_H

#define MUT_NONE 0
#define MUT_ADHESIVE_NO_UPDATE 1        /* reload from the adhesive branch on the old k2 line */
#define MUT_ADHESIVE_UPDATE_LINEAR 2    /* LIGGGHTS D1: delta_max = (k2+kadh)/(k2-k1) delta */
#define MUT_VIRGIN_UPDATE_LINEAR 3      /* delta_p = lambda_p delta instead of delta_p^n = ... */
#define MUT_DAMPING_SIGN 4              /* f_nd = -beta delta_dot */
#define MUT_DAMPING_K2 5                /* beta_n from k2 instead of k1 */
#define MUT_DAMPING_BODY_MASS 6         /* beta_n from one body's mass (2 m*) instead of m* */
#define MUT_NO_HISTORY_RESET 7          /* delta_p survives a separation */
#define MUT_F0_SIGN 8                   /* pull-off added with the wrong sign */
#define MUT_KADH_AS_RATIO 9             /* kadh taken as kadh/k1 (multiplied by k1) */
#define MUT_CHI_IGNORED 10              /* adhesive branch with exponent n instead of chi */
#define MUT_LIMIT_FORCE_IGNORES_KADH 11 /* LIGGGHTS D3: clamp whenever f0 = 0 */
#define MUT_LIMIT_FORCE_MISSING 12      /* limit_force requested, never applied */
#define MUT_UNLOAD_ON_K1 13             /* k2 ignored: unloads on the k1 curve */
#define MUT_K2_AS_RATIO 14              /* k2 taken as k2/k1 (multiplied by k1) */
#define MUT_DAMPING_MISSING 15          /* no normal dashpot */
#define MUT_FRICTION_TOTAL_NORMAL 16    /* Coulomb limit mu |f_n| although eq13 is asked for */
#define MUT_DASHPOT_WHILE_SLIDING 17    /* tangential dashpot added while sliding */
#define MUT_ADHESIVE_UPDATE_SIGN 18 /* delta_p^n <- delta^n - (kadh/k2) delta^chi: a sign slip */

#ifndef DEMKIT_MUTANT_NAME
#define DEMKIT_MUTANT_NAME "mutant"
#endif
#define FAULT(m) (DEMKIT_MUTANT == MUT_##m)

#endif

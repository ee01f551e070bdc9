/* Correct-but-different forms of the EEPA law for demkit's false-alarm self-test
 * (plugins/README.md, docs/validating-your-code.md section 6).
 *
 * plugins/variants/eepa_variant.c compiled with -DDEMKIT_VARIANT=<number> and
 * -DDEMKIT_VARIANT_NAME="<id>" is SPEC §1/§2 written in one of the ways below. Each one is
 * algebraically the same law as SPEC (so `verify plugin` must PASS it), but rounds differently:
 * the kind of rewrite a DEM developer makes without thinking. DEMKIT_VARIANT=0 is the file's own
 * plain form. Their opposite is the fault catalogue plugins/mutants/eepa_faults.h (must FAIL).
 */
#ifndef DEMKIT_EEPA_VARIANTS_H
#define DEMKIT_EEPA_VARIANTS_H

/* 0: the eq13 limit mu |f_hys + kadh delta^chi - f0|, as SPEC writes it */
#define VAR_PLAIN 0
/* 1: the eq13 limit as mu |(f_hys - f0) + kadh delta^chi| */
#define VAR_ADHESIVE_SUM_BRACKETED 1
/* 2: the eq13 limit set to exactly 0 on the adhesive branch (SPEC §2 says it is 0 there) */
#define VAR_LIMIT_ZERO_ON_ADHESIVE 2
/* 3: stores delta_p, raises it to n on every step (instead of storing delta_p^n) */
#define VAR_STORE_DELTA_P 3
/* 4: the branch chosen by comparing the three candidate forces f0 + t, f0 + k1 D, f0 - kadh C */
#define VAR_BRANCH_BY_FORCE 4
/* 5: delta_p^n updated as (k2 D - k1 D) / k2 and (k2 D + kadh C) / k2 */
#define VAR_UPDATE_VIA_FORCE 5
/* 6: delta^n and delta^chi as exp(n log delta) */
#define VAR_POW_VIA_EXP 6
/* 7: the tangential history as a displacement s, f_ts = -kt s */
#define VAR_SPRING_AS_DISPLACEMENT 7
/* 8: beta = 2 |ln e| sqrt(m* k) / sqrt(ln^2 e + pi^2) */
#define VAR_DAMPING_FORM 8
/* 9: the eq13 limit per branch: mu (k1 D + kadh C), mu |k2 (D - P) + kadh C|, 0 */
#define VAR_LIMIT_PER_BRANCH 9
/* 10: f_n = f0 + (elastic part + dashpot) */
#define VAR_SUM_ORDER 10
/* 11: declares no tangential function (verify plugin skips its ramps) */
#define VAR_NORMAL_ONLY 11

#ifndef DEMKIT_VARIANT_NAME
#define DEMKIT_VARIANT_NAME "variant"
#endif
#define VARIANT(v) (DEMKIT_VARIANT == VAR_##v)

#endif

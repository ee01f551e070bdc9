/* A second, independently written EEPA plug-in (SPEC §1/§2) for the false-alarm self-test:
 * compiled with -DDEMKIT_VARIANT=<n> it takes one of the algebraically equivalent forms listed
 * in plugins/variants/eepa_variants.h. Every variant is the correct law and must PASS
 * `demkit verify plugin` (verify/tests/test_variants.cpp); only its rounding differs.
 *
 * History (demkit_contact_state): slot[0] = delta_p^n (delta_p for VAR_STORE_DELTA_P),
 * slot[1] = branch of the last step (1 virgin, 2 k2 line, 3 adhesive), slot[2] = last total
 * normal force, spring[] = tangential spring force (displacement for VAR_SPRING_AS_DISPLACEMENT).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "demkit/contact_plugin.h"

#ifndef DEMKIT_VARIANT
#define DEMKIT_VARIANT 0
#define DEMKIT_VARIANT_NAME "eepa-variant-plain"
#endif
#include "eepa_variants.h"

enum { VIRGIN = 1, LINE = 2, ADHESIVE = 3 };

typedef struct {
  demkit_law_params p;
  double beta_n, beta_t;
} law;

static double power(double x, double e) {
  if (!(x > 0)) return 0.0;
  return VARIANT(POW_VIA_EXP) ? exp(e * log(x)) : pow(x, e);
}

static double beta_of(double m, double k, double e) {
  const double pi = 3.14159265358979323846;
  if (!(m > 0) || e >= 1) return 0.0;
  const double l = log(e);
  if (VARIANT(DAMPING_FORM)) return 2.0 * fabs(l) * sqrt(m * k) / sqrt(l * l + pi * pi);
  return sqrt(4.0 * m * k / (1.0 + (pi / l) * (pi / l)));
}

static void* create(const demkit_law_params* p) {
  if (!(p->k1 > 0) || p->k2 < p->k1 || p->f0 > 0 || p->kadh < 0 || !(p->n > 0) || !(p->chi > 0))
    return NULL;
  law* h = calloc(1, sizeof *h);
  if (!h) return NULL;
  h->p = *p;
  h->beta_n = beta_of(p->mass_star, p->k1, p->e);
  h->beta_t = beta_of(p->mass_star, p->kt, p->e);
  return h;
}

static void destroy(void* h) {
  free(h);
}

static double normal_force(void* handle, demkit_contact_state* s, double delta, double delta_dot,
                           double dt) {
  const demkit_law_params* p = &((const law*)handle)->p;
  const double beta = ((const law*)handle)->beta_n;
  (void)dt;
  if (!(delta > 0)) { /* the contact ends: forget everything */
    memset(s, 0, sizeof *s);
    s->delta = delta;
    return 0.0;
  }
  s->delta = delta;
  const double D = power(delta, p->n), C = power(delta, p->chi);
  double P = VARIANT(STORE_DELTA_P) ? power(s->slot[0], p->n) : s->slot[0];
  const double t = p->k2 * (D - P);
  int branch;
  if (VARIANT(BRANCH_BY_FORCE)) {
    const double f_line = p->f0 + t, f_virgin = p->f0 + p->k1 * D, f_adh = p->f0 - p->kadh * C;
    branch = f_line >= f_virgin ? VIRGIN : f_line > f_adh ? LINE : ADHESIVE;
  } else {
    branch = t >= p->k1 * D ? VIRGIN : t > -p->kadh * C ? LINE : ADHESIVE;
  }
  double elastic; /* f_hys - f0 */
  if (branch == VIRGIN) {
    elastic = p->k1 * D;
    P = VARIANT(UPDATE_VIA_FORCE) ? (p->k2 * D - p->k1 * D) / p->k2 : (1.0 - p->k1 / p->k2) * D;
  } else if (branch == LINE) {
    elastic = t;
  } else {
    elastic = -p->kadh * C;
    P = VARIANT(UPDATE_VIA_FORCE) ? (p->k2 * D + p->kadh * C) / p->k2 : D + p->kadh / p->k2 * C;
  }
  s->slot[0] = VARIANT(STORE_DELTA_P) ? power(P, 1.0 / p->n) : P;
  s->slot[1] = branch;
  s->delta_p = power(P, 1.0 / p->n);
  s->f_hys = p->f0 + elastic;
  double fn =
      VARIANT(SUM_ORDER) ? p->f0 + (elastic + beta * delta_dot) : s->f_hys + beta * delta_dot;
  if (p->limit_force && p->f0 == 0 && p->kadh == 0 && fn < 0) fn = 0;
  s->slot[2] = fn;
  return fn;
}

static double coulomb_limit(const demkit_law_params* p, const demkit_contact_state* s) {
  if (p->friction_limit == DEMKIT_FRICTION_TOTAL_NORMAL) return p->mu * fabs(s->slot[2]);
  const int branch = (int)s->slot[1];
  const double C = power(s->delta, p->chi);
  if ((VARIANT(LIMIT_ZERO_ON_ADHESIVE) || VARIANT(LIMIT_PER_BRANCH)) && branch == ADHESIVE)
    return 0.0;
  if (VARIANT(LIMIT_PER_BRANCH)) {
    const double D = power(s->delta, p->n);
    if (branch == VIRGIN) return p->mu * (p->k1 * D + p->kadh * C);
    return p->mu * fabs(p->k2 * (D - s->slot[0]) + p->kadh * C);
  }
  if (VARIANT(ADHESIVE_SUM_BRACKETED)) return p->mu * fabs((s->f_hys - p->f0) + p->kadh * C);
  return p->mu * fabs(s->f_hys + p->kadh * C - p->f0);
}

static int tangential_force(void* handle, demkit_contact_state* s, const double normal[3],
                            const double v_t[3], double dt, double f_t[3]) {
  const law* h = handle;
  const demkit_law_params* p = &h->p;
  int i;
  if (!(s->delta > 0)) {
    f_t[0] = f_t[1] = f_t[2] = 0.0;
    return 0;
  }
  /* R: onto the tangent plane of the new normal, magnitude kept */
  double *u = s->spring, mag0 = 0, along = 0, mag1 = 0;
  for (i = 0; i < 3; ++i) {
    mag0 += u[i] * u[i];
    along += u[i] * normal[i];
  }
  for (i = 0; i < 3; ++i) {
    u[i] -= along * normal[i];
    mag1 += u[i] * u[i];
  }
  if (mag1 > 0)
    for (i = 0; i < 3; ++i)
      u[i] *= sqrt(mag0 / mag1);
  const double limit = coulomb_limit(p, s);
  if (VARIANT(SPRING_AS_DISPLACEMENT)) { /* u = displacement, f_ts = -kt u */
    double m = 0;
    for (i = 0; i < 3; ++i) {
      u[i] += v_t[i] * dt;
      m += u[i] * u[i];
    }
    m = sqrt(m);
    const int slide = p->kt * m > limit;
    for (i = 0; i < 3; ++i) {
      if (slide) u[i] = m > 0 ? u[i] * (limit / (p->kt * m)) : 0.0;
      f_t[i] = -p->kt * u[i] - (slide ? 0.0 : h->beta_t * v_t[i]);
    }
    return 0;
  }
  double m = 0;
  for (i = 0; i < 3; ++i) {
    u[i] -= p->kt * v_t[i] * dt;
    m += u[i] * u[i];
  }
  m = sqrt(m);
  const int slide = m > limit;
  for (i = 0; i < 3; ++i) {
    if (slide) u[i] = m > 0 ? u[i] / m * limit : 0.0;
    f_t[i] = u[i] - (slide ? 0.0 : h->beta_t * v_t[i]);
  }
  return 0;
}

static const demkit_contact_plugin table = {DEMKIT_PLUGIN_ABI_VERSION,
                                            sizeof(demkit_contact_plugin),
                                            DEMKIT_VARIANT_NAME,
                                            create,
                                            destroy,
                                            normal_force,
                                            VARIANT(NORMAL_ONLY) ? NULL : tangential_force};

DEMKIT_PLUGIN_EXPORT const demkit_contact_plugin* demkit_contact_plugin_entry(void) {
  return &table;
}

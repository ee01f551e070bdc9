/* Example demkit contact plug-in: the EEPA law of SPEC §1 and the tangential model of SPEC §2,
 * written directly from SPEC as a template for your own adapter. `demkit verify plugin` must
 * pass it (tests/verify_cli.cmake).
 *
 * The same source builds the seeded faults of the mutation self-test: with -DDEMKIT_MUTANT=<n>
 * one FAULT(<name>) test below is true (plugins/mutants/eepa_faults.h); without it every one
 * is 0 and the compiler drops it. In a copy for your own code, delete them.
 *
 * History (in demkit_contact_state): slot[0] = delta_p^n, slot[1] = last total normal force,
 * spring[] = tangential spring.
 */
#include <math.h>
#include <stdlib.h>

#include "demkit/contact_plugin.h"

#ifdef DEMKIT_MUTANT
#include "../mutants/eepa_faults.h"
#else
#define FAULT(m) 0
#define DEMKIT_MUTANT_NAME "eepa-correct"
#endif

static const double pi = 3.14159265358979323846;

typedef struct {
  demkit_law_params p;
  double beta_n; /* normal dashpot, eq. 7 */
  double beta_t; /* tangential dashpot, eq. 11-12 */
} eepa;

static double dashpot(double mass_star, double k, double e) {
  if (e >= 1.0 || mass_star <= 0.0) return 0.0;
  const double r = pi / log(e);
  return sqrt(4.0 * mass_star * k / (1.0 + r * r));
}

static void* create(const demkit_law_params* p) {
  if (p->k1 <= 0 || p->k2 < p->k1 || p->f0 > 0 || p->kadh < 0 || p->n <= 0 || p->chi <= 0)
    return NULL;
  eepa* h = malloc(sizeof *h);
  if (!h) return NULL;
  h->p = *p;
  if (FAULT(KADH_AS_RATIO)) h->p.kadh = p->kadh * p->k1;
  if (FAULT(K2_AS_RATIO)) h->p.k2 = p->k2 * p->k1;
  if (FAULT(UNLOAD_ON_K1)) h->p.k2 = p->k1;
  if (FAULT(CHI_IGNORED)) h->p.chi = p->n;
  if (FAULT(F0_SIGN)) h->p.f0 = -p->f0;
  h->beta_n = dashpot(FAULT(DAMPING_BODY_MASS) ? 2 * p->mass_star : p->mass_star,
                      FAULT(DAMPING_K2) ? p->k2 : p->k1, p->e);
  if (FAULT(DAMPING_SIGN)) h->beta_n = -h->beta_n;
  if (FAULT(DAMPING_MISSING)) h->beta_n = 0;
  h->beta_t = dashpot(p->mass_star, p->kt, p->e);
  return h;
}

static void destroy(void* h) {
  free(h);
}

static double normal_force(void* handle, demkit_contact_state* s, double delta, double delta_dot,
                           double dt) {
  const eepa* h = handle;
  const demkit_law_params* p = &h->p;
  (void)dt;
  s->delta = delta;
  if (!(delta > 0)) { /* separation: the contact and all its history end */
    if (!FAULT(NO_HISTORY_RESET)) s->slot[0] = s->delta_p = 0;
    s->slot[1] = 0;
    s->f_hys = 0;
    s->spring[0] = s->spring[1] = s->spring[2] = 0;
    return 0.0;
  }
  const double dn = pow(delta, p->n), dc = pow(delta, p->chi);
  const double lambda_p = 1.0 - p->k1 / p->k2;
  const double trial = p->k2 * (dn - s->slot[0]);
  double f;
  if (trial >= p->k1 * dn) { /* virgin loading: the k2 line through the k1 curve */
    f = p->f0 + p->k1 * dn;
    s->slot[0] = FAULT(VIRGIN_UPDATE_LINEAR) ? pow(lambda_p * delta, p->n) : lambda_p * dn;
  } else if (trial > -p->kadh * dc) { /* unloading / reloading on the k2 line */
    f = p->f0 + trial;
  } else { /* adhesive branch: a new k2 line through the current point */
    f = p->f0 - p->kadh * dc;
    if (FAULT(ADHESIVE_UPDATE_LINEAR))
      s->slot[0] = lambda_p * pow((p->k2 + p->kadh) / (p->k2 - p->k1) * delta, p->n);
    else if (FAULT(ADHESIVE_UPDATE_SIGN))
      s->slot[0] = dn - (p->kadh / p->k2) * dc;
    else if (!FAULT(ADHESIVE_NO_UPDATE))
      s->slot[0] = dn + (p->kadh / p->k2) * dc;
  }
  s->delta_p = s->slot[0] > 0 ? pow(s->slot[0], 1.0 / p->n) : 0.0;
  s->f_hys = f;
  double fn = f + h->beta_n * delta_dot;
  int clamp = p->limit_force && p->f0 == 0 && p->kadh == 0;
  if (FAULT(LIMIT_FORCE_IGNORES_KADH)) clamp = p->limit_force && p->f0 == 0;
  if (FAULT(LIMIT_FORCE_MISSING)) clamp = 0;
  if (clamp && fn < 0) fn = 0;
  s->slot[1] = fn;
  return fn;
}

static double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static int tangential_force(void* handle, demkit_contact_state* s, const double normal[3],
                            const double v_t[3], double dt, double f_t[3]) {
  const eepa* h = handle;
  const demkit_law_params* p = &h->p;
  int i;
  if (!(s->delta > 0)) {
    for (i = 0; i < 3; ++i)
      f_t[i] = 0;
    return 0;
  }
  /* R: remove the component along the (new) normal, keep the magnitude */
  const double old_mag = sqrt(dot3(s->spring, s->spring));
  const double along = dot3(s->spring, normal);
  for (i = 0; i < 3; ++i)
    s->spring[i] -= along * normal[i];
  const double new_mag = sqrt(dot3(s->spring, s->spring));
  if (new_mag > 0)
    for (i = 0; i < 3; ++i)
      s->spring[i] *= old_mag / new_mag;
  for (i = 0; i < 3; ++i)
    s->spring[i] -= p->kt * v_t[i] * dt;
  /* Coulomb limit: eq. 13, or the total normal force of this step */
  const int total =
      p->friction_limit == DEMKIT_FRICTION_TOTAL_NORMAL || FAULT(FRICTION_TOTAL_NORMAL);
  const double limit = total ? p->mu * fabs(s->slot[1])
                             : p->mu * fabs(s->f_hys + p->kadh * pow(s->delta, p->chi) - p->f0);
  const double mag = sqrt(dot3(s->spring, s->spring));
  if (mag > limit) { /* sliding: the spring is capped, no dashpot */
    for (i = 0; i < 3; ++i) {
      s->spring[i] = mag > 0 ? s->spring[i] * limit / mag : 0;
      f_t[i] = s->spring[i] - (FAULT(DASHPOT_WHILE_SLIDING) ? h->beta_t * v_t[i] : 0.0);
    }
  } else {
    for (i = 0; i < 3; ++i)
      f_t[i] = s->spring[i] - h->beta_t * v_t[i];
  }
  return 0;
}

static const demkit_contact_plugin table = {DEMKIT_PLUGIN_ABI_VERSION,
                                            sizeof(demkit_contact_plugin),
                                            DEMKIT_MUTANT_NAME,
                                            create,
                                            destroy,
                                            normal_force,
                                            tangential_force};

DEMKIT_PLUGIN_EXPORT const demkit_contact_plugin* demkit_contact_plugin_entry(void) {
  return &table;
}

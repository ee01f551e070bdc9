/* Seeded faults of the EEPA law for demkit's mutation self-test (plugins/README.md).
 *
 * One source, compiled once per fault with -DDEMKIT_MUTANT=<number> and
 * -DDEMKIT_MUTANT_NAME="<id>": every plug-in is SPEC §1/§2 except for exactly one deliberate
 * mistake, each one a mistake real DEM codes make. DEMKIT_MUTANT=0 is the unmutated control,
 * which must pass. The ids are the names of verify's fault catalogue (verify/faults.cpp), so
 * the tests can check that the recogniser names the fault that was planted.
 */
#include <math.h>
#include <stdlib.h>

#include "demkit/contact_plugin.h"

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

#ifndef DEMKIT_MUTANT
#error "compile with -DDEMKIT_MUTANT=<number>"
#endif
#ifndef DEMKIT_MUTANT_NAME
#define DEMKIT_MUTANT_NAME "mutant"
#endif
#define IS(m) (DEMKIT_MUTANT == MUT_##m)

static const double pi = 3.14159265358979323846;

typedef struct {
  demkit_law_params p;
  double beta_n, beta_t;
} law;

static double dashpot(double mass, double k, double e) {
  if (e >= 1.0 || mass <= 0.0) return 0.0;
  const double r = pi / log(e);
  return sqrt(4.0 * mass * k / (1.0 + r * r));
}

static void* create(const demkit_law_params* p) {
  law* h = malloc(sizeof *h);
  if (!h) return NULL;
  h->p = *p;
  if (IS(KADH_AS_RATIO)) h->p.kadh = p->kadh * p->k1;
  if (IS(K2_AS_RATIO)) h->p.k2 = p->k2 * p->k1;
  if (IS(UNLOAD_ON_K1)) h->p.k2 = p->k1;
  if (IS(CHI_IGNORED)) h->p.chi = p->n;
  if (IS(F0_SIGN)) h->p.f0 = -p->f0;
  h->beta_n = dashpot(IS(DAMPING_BODY_MASS) ? 2 * p->mass_star : p->mass_star,
                      IS(DAMPING_K2) ? p->k2 : p->k1, p->e);
  if (IS(DAMPING_SIGN)) h->beta_n = -h->beta_n;
  if (IS(DAMPING_MISSING)) h->beta_n = 0;
  h->beta_t = dashpot(p->mass_star, p->kt, p->e);
  return h;
}

static void destroy(void* h) {
  free(h);
}

static double normal_force(void* handle, demkit_contact_state* s, double delta, double delta_dot,
                           double dt) {
  const law* h = handle;
  const demkit_law_params* p = &h->p;
  (void)dt;
  s->delta = delta;
  if (!(delta > 0)) {
    if (!IS(NO_HISTORY_RESET)) s->slot[0] = 0;
    s->slot[1] = 0;
    s->f_hys = 0;
    s->spring[0] = s->spring[1] = s->spring[2] = 0;
    return 0.0;
  }
  const double dn = pow(delta, p->n), dc = pow(delta, p->chi);
  const double lam = 1.0 - p->k1 / p->k2;
  const double trial = p->k2 * (dn - s->slot[0]);
  double f;
  if (trial >= p->k1 * dn) {
    f = p->f0 + p->k1 * dn;
    s->slot[0] = IS(VIRGIN_UPDATE_LINEAR) ? pow(lam * delta, p->n) : lam * dn;
  } else if (trial > -p->kadh * dc) {
    f = p->f0 + trial;
  } else {
    f = p->f0 - p->kadh * dc;
    if (IS(ADHESIVE_UPDATE_LINEAR))
      s->slot[0] = lam * pow((p->k2 + p->kadh) / (p->k2 - p->k1) * delta, p->n);
    else if (!IS(ADHESIVE_NO_UPDATE))
      s->slot[0] = dn + (p->kadh / p->k2) * dc;
  }
  s->delta_p = s->slot[0] > 0 ? pow(s->slot[0], 1.0 / p->n) : 0.0;
  s->f_hys = f;
  double fn = f + h->beta_n * delta_dot;
  int clamp = p->limit_force && p->f0 == 0 && p->kadh == 0;
  if (IS(LIMIT_FORCE_IGNORES_KADH)) clamp = p->limit_force && p->f0 == 0;
  if (IS(LIMIT_FORCE_MISSING)) clamp = 0;
  if (clamp && fn < 0) fn = 0;
  s->slot[1] = fn;
  return fn;
}

static double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static int tangential_force(void* handle, demkit_contact_state* s, const double normal[3],
                            const double v_t[3], double dt, double f_t[3]) {
  const law* h = handle;
  const demkit_law_params* p = &h->p;
  int i;
  if (!(s->delta > 0)) {
    for (i = 0; i < 3; ++i)
      f_t[i] = 0;
    return 0;
  }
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
  const int total = p->friction_limit == DEMKIT_FRICTION_TOTAL_NORMAL || IS(FRICTION_TOTAL_NORMAL);
  const double limit = total ? p->mu * fabs(s->slot[1])
                             : p->mu * fabs(s->f_hys + p->kadh * pow(s->delta, p->chi) - p->f0);
  const double mag = sqrt(dot3(s->spring, s->spring));
  if (mag > limit) {
    for (i = 0; i < 3; ++i) {
      s->spring[i] = mag > 0 ? s->spring[i] * limit / mag : 0;
      f_t[i] = s->spring[i] - (IS(DASHPOT_WHILE_SLIDING) ? h->beta_t * v_t[i] : 0.0);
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

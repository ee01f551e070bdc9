/* demkit contact plug-in ABI, version 1 (pure C; usable from C and C++).
 *
 * A plug-in is a shared library (a CMake MODULE) that exports one function,
 *
 *     const demkit_contact_plugin* demkit_contact_plugin_entry(void);
 *
 * returning a static table of function pointers. `demkit verify plugin LIB.so` dlopens the
 * library, checks `abi_version == DEMKIT_PLUGIN_ABI_VERSION` and `struct_size`, creates one
 * handle per parameter set and drives contacts through the functions below, comparing every
 * force with the independent oracle (docs/validating-your-code.md).
 *
 * Conventions (SPEC §1, §2): SI units; overlap delta > 0 when the bodies interpenetrate;
 * delta_dot = d delta / dt, positive while approaching; the normal force is positive when
 * repulsive. The caller zero-initialises a demkit_contact_state once, before the first call of
 * a contact, and never touches it afterwards: the plug-in owns every field, and must itself
 * clear its history when it sees delta <= 0 (SPEC §1: at separation all history is lost).
 *
 * Versioning: any change to a struct layout or a function signature below increments
 * DEMKIT_PLUGIN_ABI_VERSION; the entry symbol name stays the same, so a stale plug-in is
 * refused with a clear message instead of crashing.
 */
#ifndef DEMKIT_CONTACT_PLUGIN_H
#define DEMKIT_CONTACT_PLUGIN_H

#define DEMKIT_PLUGIN_ABI_VERSION 1
#define DEMKIT_PLUGIN_ENTRY_SYMBOL "demkit_contact_plugin_entry"

#if defined(_WIN32)
#define DEMKIT_PLUGIN_EXPORT __declspec(dllexport)
#else
#define DEMKIT_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* friction_limit values (SPEC §2) */
#define DEMKIT_FRICTION_EQ13 0         /* mu |f_hys + kadh delta^chi - f0| (default) */
#define DEMKIT_FRICTION_TOTAL_NORMAL 1 /* mu |f_n| */

/* The SPEC §9 contact-law block, already validated by demkit (k2 >= k1 > 0, f0 <= 0, ...). */
typedef struct demkit_law_params {
  double k1;          /* virgin loading stiffness, N/m^n */
  double k2;          /* unloading/reloading stiffness, N/m^n */
  double f0;          /* constant pull-off force, N, <= 0 (negative = attractive) */
  double kadh;        /* adhesive stiffness, N/m^chi, >= 0 */
  double n;           /* overlap exponent, > 0 */
  double chi;         /* adhesive exponent, > 0 (= n unless given) */
  double e;           /* restitution parameter of the dashpots, (0, 1] */
  double kt;          /* tangential stiffness, N/m */
  double mu;          /* sliding friction coefficient */
  double mu_r;        /* rolling friction coefficient */
  int friction_limit; /* DEMKIT_FRICTION_EQ13 or DEMKIT_FRICTION_TOTAL_NORMAL */
  int limit_force;    /* 1: f_n = max(f_n, 0) when f0 = kadh = 0 (SPEC §1 variant) */
  double mass_star;   /* reduced mass m*, kg (0 when not given; then e = 1) */
} demkit_law_params;

#define DEMKIT_STATE_SLOTS 8

/* Per-contact state, zero-initialised by the caller before the first step of a contact. */
typedef struct demkit_contact_state {
  double delta_p;                  /* plastic overlap delta_p (m), reported for diagnostics */
  double f_hys;                    /* last hysteretic force (N), for the tangential limit */
  double delta;                    /* last overlap seen (m) */
  double spring[3];                /* tangential spring f_ts (N) */
  double slot[DEMKIT_STATE_SLOTS]; /* free for the plug-in's own history */
} demkit_contact_state;

typedef struct demkit_contact_plugin {
  unsigned abi_version; /* DEMKIT_PLUGIN_ABI_VERSION */
  unsigned struct_size; /* sizeof(demkit_contact_plugin) */
  const char* name;     /* short name printed in reports */

  /* A handle for one parameter set, or NULL when the plug-in refuses the parameters. */
  void* (*create)(const demkit_law_params* params);
  void (*destroy)(void* handle);

  /* One time step of the normal contact: returns the total normal force f_n (N) at overlap
   * `delta` moving at `delta_dot`, and updates `state`. Called for every step of a path,
   * also for delta <= 0 (return 0 and clear the history there). `dt` is the step length (s). */
  double (*normal_force)(void* handle, demkit_contact_state* state, double delta, double delta_dot,
                         double dt);

  /* Optional (may be NULL): one time step of the tangential contact, called right after
   * normal_force of the same step. `normal` is the unit normal, `v_t` the tangential relative
   * velocity of the contact point (m/s, perpendicular to normal). Writes the tangential force
   * f_t (N, opposing v_t while sticking) and returns 0, or non-zero on an internal error. */
  int (*tangential_force)(void* handle, demkit_contact_state* state, const double normal[3],
                          const double v_t[3], double dt, double f_t[3]);
} demkit_contact_plugin;

typedef const demkit_contact_plugin* (*demkit_contact_plugin_entry_fn)(void);

/* The one symbol a plug-in exports. */
DEMKIT_PLUGIN_EXPORT const demkit_contact_plugin* demkit_contact_plugin_entry(void);

#ifdef __cplusplus
}
#endif

#endif /* DEMKIT_CONTACT_PLUGIN_H */

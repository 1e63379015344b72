/*
 * osf_predict.c - Eqs. 1, 2, 8, 9, 10 over every profile of a table, flags, envelope.
 * Double and float kinds; the fixed kind lives in osf_predict_fixed.c.
 */
#include "osf_internal.h"

#if defined(OSF_NUMERIC_DOUBLE) || defined(OSF_NUMERIC_FLOAT)

/* Per-call terms shared by every profile. */
typedef struct {
    osf_real u;  /* cos(gamma) / V_i^2, s^2/m^2 (gravity term of Eq. 10 per g D_ref) */
    osf_real qv; /* rho V_i^2 = 2 q, Pa */
    osf_real rho;
} call_terms;

static osf_status check_input(const osf_table *t, const osf_input *in)
{
    osf_real v = in->v_i_mps;
    osf_real r = in->rho_kgpm3;
    osf_real g = in->gamma_from_vertical_rad;
    if (!OSF_IS_FINITE(v)) {
        return OSF_E_V_I_NOT_FINITE;
    }
    if (!(v >= t->v_i_min && v <= t->v_i_max)) {
        return OSF_E_V_I_RANGE;
    }
    if (!OSF_IS_FINITE(r)) {
        return OSF_E_RHO_NOT_FINITE;
    }
    if (!(r >= t->rho_min && r <= t->rho_max)) {
        return OSF_E_RHO_RANGE;
    }
    if (!OSF_IS_FINITE(g)) {
        return OSF_E_GAMMA_NOT_FINITE;
    }
    if (!(g >= OSF_R(0.0) && g <= t->gamma_max)) {
        return OSF_E_GAMMA_RANGE;
    }
    return OSF_OK;
}

static call_terms terms(const osf_input *in)
{
    call_terms c;
    osf_real v2 = in->v_i_mps * in->v_i_mps;
    c.u = osf_cos(in->gamma_from_vertical_rad) / v2;
    c.qv = in->rho_kgpm3 * v2;
    c.rho = in->rho_kgpm3;
    return c;
}

/* Eq. 9: the quartic for Z >= 0, its linearization for Z < 0 (paper, section V.A). */
static osf_real j_of_z(osf_real z)
{
    osf_real poly = OSF_R(1.0) +
                    z * (-OSF_R(OSF_J1) +
                         z * (OSF_R(OSF_J2) + z * (-OSF_R(OSF_J3) + z * (-OSF_R(OSF_J4)))));
    osf_real lin = OSF_R(1.0) - OSF_R(OSF_J1) * z;
    return (z < OSF_R(0.0)) ? lin : poly;
}

static uint32_t flags_of(const osf_table *t, osf_real r_m, osf_real z)
{
    uint32_t f = 0u;
    f |= (r_m > t->rm_cutoff) ? OSF_FLAG_RM_ABOVE_CUTOFF : 0u;
    f |= (r_m < t->rm_lo || r_m > t->rm_hi) ? OSF_FLAG_RM_EXTRAPOLATED : 0u;
    f |= (z < t->z_fit_min) ? OSF_FLAG_Z_BELOW_FIT : 0u;
    f |= (z >= t->z_fit_max) ? OSF_FLAG_Z_ABOVE_FIT : 0u;
    return f;
}

/* Eqs. 8-10 and 1 for one profile at mass ratio r_m. */
static void eval(const osf_table *t, const osf_profile *p, const call_terms *c, osf_real r_m,
                 osf_real z, osf_profile_result *out)
{
    osf_real j = j_of_z(z);
    osf_real ck = p->k_ck * j;
    out->r_m = r_m;
    out->z = z;
    out->j = j;
    out->c_k = ck;
    out->f_max = c->qv * p->k_f * ck;
    out->flags = flags_of(t, r_m, z);
}

static osf_status check_call(const osf_table *t, const osf_input *in)
{
    osf_status st = osf__check_table(t, in);
    return (st != OSF_OK) ? st : check_input(t, in);
}

osf_status osf_predict(const osf_table *table, const osf_input *input, osf_result *result)
{
    osf_status st;
    call_terms c;
    osf_real sum = OSF_R(0.0);
    uint32_t i;

    if (result == NULL) {
        return OSF_E_NULL;
    }
    osf__zero_result(result);
    st = check_call(table, input);
    if (st != OSF_OK) {
        return st;
    }
    c = terms(input);
    result->envelope.flags = 0u;
    for (i = 0u; i < table->count; i++) {
        const osf_profile *p = &table->profile[i];
        osf_profile_result *r = &result->profile[i];
        osf_real r_m = p->k_rm * c.rho;
        osf_real z = p->k_zr * c.rho - p->k_zg * c.u;
        eval(table, p, &c, r_m, z, r);
        osf__envelope_add(&result->envelope, i, r->f_max, r->flags);
        sum += r->f_max;
    }
    result->count = table->count;
    result->envelope.mean = sum / (osf_real)table->count;
    return OSF_OK;
}

osf_status osf_profile_at(const osf_table *table, uint32_t index, const osf_input *input,
                          osf_ratio r_m, osf_profile_result *out)
{
    osf_status st;
    call_terms c;
    const osf_profile *p;
    osf_real z;

    if (out == NULL) {
        return OSF_E_NULL;
    }
    osf__zero_profile(out);
    st = check_call(table, input);
    if (st != OSF_OK) {
        return st;
    }
    if (index >= table->count) {
        return OSF_E_INDEX;
    }
    if (!OSF_IS_FINITE(r_m)) {
        return OSF_E_R_M_NOT_FINITE;
    }
    if (!(r_m > OSF_R(0.0) && r_m <= OSF_R(OSF_LIM_R_M_MAX))) {
        return OSF_E_R_M_RANGE;
    }
    p = &table->profile[index];
    c = terms(input);
    z = p->k_zc * r_m - p->k_zg * c.u;
    if (!(z >= OSF_R(OSF_Z_HARD_MIN) && z <= OSF_R(OSF_Z_HARD_MAX))) {
        return OSF_E_Z_RANGE;
    }
    eval(table, p, &c, r_m, z, out);
    return OSF_OK;
}

/*
 * Horner in x^2 (see osf_internal.h for the fit and its error). x is clamped to
 * [0, pi/2] and the result to >= 0: the fit dips below 0 in the last 2.2e-10 rad before
 * pi/2 and is negative at pi/2 itself in both real kinds, so x >= pi/2 gives exactly 0
 * and horizontal flight reduces Eq. 10 to Eqs. 5b/6b without residue.
 */
osf_ratio osf_cos(osf_angle x)
{
    osf_real a = (x > OSF_R(0.0)) ? x : OSF_R(0.0);
    osf_real t;
    osf_real c;
    a = (a < OSF_R(OSF_HALF_PI)) ? a : OSF_R(OSF_HALF_PI);
    t = a * a;
    c = OSF_R(OSF_COS_C0) +
        t * (OSF_R(OSF_COS_C1) +
             t * (OSF_R(OSF_COS_C2) +
                  t * (OSF_R(OSF_COS_C3) + t * (OSF_R(OSF_COS_C4) + t * OSF_R(OSF_COS_C5)))));
    return (c > OSF_R(0.0)) ? c : OSF_R(0.0);
}

#endif

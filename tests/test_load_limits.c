/* SPDX-License-Identifier: Apache-2.0 */
/*
 * test_load_limits.c - the table loader's field checks in each kind, on images made by the
 * host encoder: a NaN or infinite field refused with its field, profile and offset named;
 * huge, negative and subnormal values out of range; tables inside the double kind's limits
 * but outside the fixed kind's own (range table: S, the Eq. 8 prefactor, H n_fill C_z, R_m at
 * rho_max, the C_z term of Z) refused by the fixed kind with the specific status and
 * accepted by the others; R_m flags with an extrapolation bound beyond Q26; the Z guard at
 * the one-member-open corner (Eq. 10 with R_m / N) refusing a cluster whose every-member-open
 * corners pass, and accepting it as a single member; the Z guard exactly at both of its
 * closed bounds and one ulp beyond (and at the fixed kind's Q26 rounding of 1.2), the fixed
 * kind's R_m bound at 10 exactly, its H n_fill C_z and C_z-term bounds exactly at 64 and 16
 * and one ulp beyond; the image CRC-32 (by 4-bit table lookups) against its catalogue check
 * value and the host's bitwise CRC.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "lib/osfh_bytes.h"
#include "lib/osfh_image.h"
#include "lib/osfh_kind.h"
#include "osf_internal.h"
#include "osf_test.h"

static uint64_t bits_of(double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    return u;
}

static osfh_table base;

static void base_table(void)
{
    osfh_profile *p = &base.p[0];
    osfh_table_init(&base, "kinds", 3000.0, 40.0, 300.0, 0.1, 1.3);
    base.count = 1;
    memset(p, 0, sizeof *p);
    snprintf(p->test, sizeof p->test, "T");
    snprintf(p->member, sizeof p->member, "M");
    p->h = 0.5;
    p->d_ref = 7.0;
    p->s = 30.0;
    p->n_fill = 20.0;
    p->i_chute = 0.5;
    p->c_z = 0.2;
    p->r_m_test = 0.05;
    p->v_i_test = 83.0;
    p->c_k_test = 0.7;
    p->cos_gamma_test = 1.0;
}

static osf_status load_of(const osfh_table *ht, osf_diag *d)
{
    static uint8_t img[OSF_IMAGE_MAX_BYTES];
    static osf_table t;
    size_t len = osfh_image_encode(ht, img, sizeof img);
    OSF_CHECK(len > 0, "encode");
    return osf_table_load(img, len, &t, d);
}

/* Patch one binary64 field of an encoded image and fix the CRC. */
static osf_status load_patched(uint32_t off, uint64_t bits, osf_diag *d)
{
    static uint8_t img[OSF_IMAGE_MAX_BYTES];
    static osf_table t;
    size_t len = osfh_image_encode(&base, img, sizeof img);
    uint32_t crc;
    int i;
    for (i = 0; i < 8; i++) img[off + (unsigned)i] = (uint8_t)(bits >> (8 * i));
    crc = osf__crc32(img, len - 4);
    for (i = 0; i < 4; i++) img[len - 4 + (unsigned)i] = (uint8_t)(crc >> (8 * i));
    return osf_table_load(img, len, &t, d);
}

/* Tables inside the double kind's limits but outside the fixed kind's own (its range
 * table): what each changes in the base table (KEEP: unchanged), and the status, field and
 * profile the fixed kind refuses it with (field -1, profile -2: not checked). */
#define KEEP (-1.0)
typedef struct {
    const char *what;
    double s, d_ref, h, n_fill, c_z, i_chute, mass, v_i_min, v_i_max, rho_max;
    osf_status fixed_status;
    int fixed_field, fixed_profile;
} fixed_case;
static const fixed_case fixed_cases[] = {
    /* S = 0.05 m^2: inside the double limits, under the fixed kind's 0.1 */
    {"S 0.05", 0.05, 0.2, KEEP, KEEP, KEEP, KEEP, KEEP, KEEP, KEEP, KEEP, OSF_E_FIELD_RANGE,
     OSF_FIELD_S, -2},
    /* Eq. 8 prefactor 6.3e-4 < 0.01 */
    {"ck_prefactor 6.3e-4", 0.1, 10.0, KEEP, KEEP, 0.01, 1.0, KEEP, KEEP, KEEP, KEEP,
     OSF_E_FIELD_RANGE, OSF_FIELD_CK_PREFACTOR, -2},
    /* H n_fill C_z = 100 > 64, Z stays in range (tiny R_m, V_i >= 200) */
    {"H n_fill C_z = 100 (on hn)", 10.0, 10.0, 5.0, 100.0, 0.2, KEEP, 1e5, 200.0, 300.0, KEEP,
     OSF_E_FIELD_RANGE, OSF_FIELD_HN, -2},
    /* R_m at rho_max = 143 > 10 with a tiny Z term */
    {"R_m(rho_max) 143", 2000.0, 50.0, 0.1, 0.5, 0.01, 0.05, 1000.0, KEEP, KEEP, 1.6,
     OSF_E_ENVELOPE_Z, OSF_FIELD_NONE, 0},
};

static void set(double *field, double v)
{
    if (v != KEEP) {
        *field = v;
    }
}

/* The fixed kind refuses the case as stated; every other kind loads it. */
static void fixed_refuses(const fixed_case *c)
{
    osfh_table t = base;
    osf_diag d;
    osf_status st;
    set(&t.p[0].s, c->s), set(&t.p[0].d_ref, c->d_ref), set(&t.p[0].h, c->h);
    set(&t.p[0].n_fill, c->n_fill), set(&t.p[0].c_z, c->c_z), set(&t.p[0].i_chute, c->i_chute);
    set(&t.total_mass, c->mass), set(&t.v_i_min, c->v_i_min), set(&t.v_i_max, c->v_i_max);
    set(&t.rho_max, c->rho_max);
    st = load_of(&t, &d);
#if defined(OSF_NUMERIC_FIXED)
    OSF_CHECK(st == c->fixed_status && (c->fixed_field < 0 || (int)d.field == c->fixed_field) &&
                  (c->fixed_profile < -1 || d.profile == c->fixed_profile),
              "fixed: %s refused: %s %s", c->what, osf_status_name(st), osf_field_name(d.field));
#else
    OSF_CHECK(st == OSF_OK, "%s accepted: %s %s", c->what, osf_status_name(st),
              osf_field_name(d.field));
#endif
}

static void validator(void)
{
    osf_diag d;
    osf_status st;
    osfh_table t;
    const uint32_t c_z_off = OSF_IMAGE_HEADER_BYTES + OSF_OFF_PF(OSF_PF_C_Z);
    const uint64_t bad[3] = {0x7FF8000000000000ull, 0x7FF0000000000000ull, 0xFFF0000000000000ull};
    int i;
    base_table();
    st = load_of(&base, &d);
    OSF_CHECK(st == OSF_OK, "base table loads: %s", osf_status_name(st));
    for (i = 0; i < 3; i++) {
        st = load_patched(c_z_off, bad[i], &d);
        OSF_CHECK(st == OSF_E_FIELD_NOT_FINITE && d.field == OSF_FIELD_C_Z && d.profile == 0 &&
                      d.offset == c_z_off,
                  "c_z %016llx: %s field %s profile %d offset %u", (unsigned long long)bad[i],
                  osf_status_name(st), osf_field_name(d.field), (int)d.profile, (unsigned)d.offset);
        st = load_patched(OSF_OFF_HF(OSF_HF_RHO_MAX), bad[i], &d);
        OSF_CHECK(st == OSF_E_FIELD_NOT_FINITE && d.field == OSF_FIELD_RHO_MAX && d.profile == -1,
                  "rho_max not finite: %s %s", osf_status_name(st), osf_field_name(d.field));
    }
    st = load_patched(c_z_off, bits_of(1e300), &d);
    OSF_CHECK(st == OSF_E_FIELD_RANGE && d.field == OSF_FIELD_C_Z, "c_z huge: %s",
              osf_status_name(st));
    st = load_patched(c_z_off, bits_of(-0.2), &d);
    OSF_CHECK(st == OSF_E_FIELD_RANGE && d.field == OSF_FIELD_C_Z, "c_z negative: %s",
              osf_status_name(st));
    st = load_patched(c_z_off, 0x0000000000000001ull, &d);
    OSF_CHECK(st == OSF_E_FIELD_RANGE && d.field == OSF_FIELD_C_Z, "c_z subnormal: %s",
              osf_status_name(st));

    /* rm_hi = 100 x 0.5 = 50, beyond Q26's 32 in the fixed kind's flag copy: R_m <= 10
     * must still not be flagged as extrapolated above */
    t = base;
    t.rm_ext_hi = 100.0;
    t.p[0].r_m_test = 0.5;
    st = load_of(&t, &d);
    OSF_CHECK(st == OSF_OK, "rm_ext_hi 100: %s", osf_status_name(st));
    if (st == OSF_OK) {
        static osf_table tt;
        static uint8_t img2[OSF_IMAGE_MAX_BYTES];
        osf_profile_result pr;
        osf_input in;
        size_t len2 = osfh_image_encode(&t, img2, sizeof img2);
        (void)osf_table_load(img2, len2, &tt, &d);
        in.v_i_mps = osfh_speed(100.0);
        in.rho_kgpm3 = osfh_density(0.5);
        in.gamma_from_vertical_rad = osfh_angle(0.0);
        st = osf_profile_at(&tt, 0, &in, osfh_ratio(9.0), &pr);
        OSF_CHECK(st == OSF_E_Z_RANGE ||
                      (st == OSF_OK && (pr.flags & OSF_FLAG_RM_EXTRAPOLATED) == 0u),
                  "R_m 9 under rm_hi 50: %s flags %u", osf_status_name(st), (unsigned)pr.flags);
        st = osf_profile_at(&tt, 0, &in, osfh_ratio(0.5), &pr);
        OSF_CHECK(st == OSF_OK && (pr.flags & OSF_FLAG_RM_EXTRAPOLATED) == 0u,
                  "R_m 0.5 inside [0.25, 50]: %s flags %u", osf_status_name(st), (unsigned)pr.flags);
        st = osf_profile_at(&tt, 0, &in, osfh_ratio(0.1), &pr);
        OSF_CHECK(st == OSF_OK && (pr.flags & OSF_FLAG_RM_EXTRAPOLATED) != 0u,
                  "R_m 0.1 below rm_lo 0.25: %s flags %u", osf_status_name(st), (unsigned)pr.flags);
    }
    for (i = 0; i < (int)(sizeof fixed_cases / sizeof fixed_cases[0]); i++) {
        fixed_refuses(&fixed_cases[i]);
    }
    /* C_z term of Z = 20 at rho_max, balanced by gravity: Z in [-1.6, 0.5] */
    {
        double g = 9.80665, k_zc, s15;
        t = base;
        t.p[0].h = 5.0;
        t.p[0].d_ref = 100.0;
        t.v_i_min = 100.0;
        t.v_i_max = 105.0;
        t.rho_min = 1.59;
        t.rho_max = 1.6;
        t.gamma_max = 0.0;
        t.p[0].n_fill = 19.5 * 105.0 * 105.0 / (5.0 * g * 100.0);
        t.p[0].c_z = 0.25;
        t.p[0].s = 100.0;
        t.p[0].i_chute = 1.0;
        k_zc = 5.0 * t.p[0].n_fill * 0.25;
        s15 = pow(100.0, 1.5);
        t.total_mass = 1.6 * s15 * k_zc / 20.0;
        st = load_of(&t, &d);
#if defined(OSF_NUMERIC_FIXED)
        OSF_CHECK(st == OSF_E_ENVELOPE_Z, "fixed: Z term 20 > 16 refused: %s", osf_status_name(st));
#else
        OSF_CHECK(st == OSF_OK, "Z term 20 accepted: %s %s", osf_status_name(st),
                  osf_field_name(d.field));
#endif
        t.total_mass = 1.6 * s15 * k_zc / 15.0; /* term 15: accepted by every kind */
        t.p[0].n_fill = 14.5 * 105.0 * 105.0 / (5.0 * g * 100.0);
        t.total_mass = 1.6 * s15 * (5.0 * t.p[0].n_fill * 0.25) / 15.0;
        st = load_of(&t, &d);
        OSF_CHECK(st == OSF_OK, "Z term 15 accepted: %s %s", osf_status_name(st),
                  osf_field_name(d.field));
    }
}

/*
 * Every binary64 field at each of its limits and one ulp either side (osf_schema.h: the value
 * must lie in [lo, hi], or (lo, hi] where the lower bound is OPEN; the fixed kind's own lower
 * bounds where it has them): only the field changed in the base image. At lo: refused for
 * this field's range if and only if the bound is open; one ulp below lo and above hi:
 * refused; one ulp above lo, at hi, one ulp below hi: not refused for this field's range (a
 * derived check may still refuse). A refusal names the field, -1 or the profile, and the
 * field's offset. The envelope pairs (v_i_min < v_i_max, rho_min < rho_max) skip the side
 * that would cross their partner; that order is checked at its own edge below.
 */
static const double limit_of[OSF_LIMIT_COUNT] = {
#define LIMIT_OF(id, value) (value),
    OSF_SCHEMA_LIMITS(LIMIT_OF)
#undef LIMIT_OF
};
#define IS_OPEN 1
#define IS_CLOSED 0
#if defined(OSF_NUMERIC_FIXED)
#define KLO(lo, lob, fxlo, fxlob) OSF_LIMIT_##fxlo, IS_##fxlob
#else
#define KLO(lo, lob, fxlo, fxlob) OSF_LIMIT_##lo, IS_##lob
#endif
typedef struct {
    const char *name;
    osf_field field;
    int lo, open, hi;
    uint32_t off;
    int32_t profile;
} edge_field;
static const edge_field edge_fields[] = {
#define H_EDGE(id, name, unit, type, lo, lob, hi, fxlo, fxlob, role, doc)                     \
    {#name, OSF_FIELD_##id, KLO(lo, lob, fxlo, fxlob), OSF_LIMIT_##hi,                        \
     OSF_OFF_HF(OSF_HF_##id), -1},
    OSF_SCHEMA_HEADER_F64(H_EDGE)
#undef H_EDGE
#define P_EDGE(id, name, unit, type, lo, lob, hi, fxlo, fxlob, role, doc)                     \
    {#name, OSF_FIELD_##id, KLO(lo, lob, fxlo, fxlob), OSF_LIMIT_##hi,                        \
     OSF_IMAGE_HEADER_BYTES + OSF_OFF_PF(OSF_PF_##id), 0},
    OSF_SCHEMA_PROFILE_F64(P_EDGE)
#undef P_EDGE
};

static void edge_expect(const edge_field *f, double v, int refused, const char *where)
{
    osf_diag d;
    osf_status st = load_patched(f->off, bits_of(v), &d);
    int got = st == OSF_E_FIELD_RANGE && d.field == f->field;
    OSF_CHECK(got == refused, "%s = %.17g (%s): %s, field %s: want %s", f->name, v, where,
              osf_status_name(st), osf_field_name(d.field),
              refused ? "refused for its range" : "not refused for its range");
    if (got) {
        OSF_CHECK(d.profile == f->profile && d.offset == f->off,
                  "%s refused: diag profile %d offset %u, want %d %u", f->name, (int)d.profile,
                  (unsigned)d.offset, (int)f->profile, (unsigned)f->off);
    }
}

static void limit_edges(void)
{
    unsigned i;
    for (i = 0; i < sizeof edge_fields / sizeof edge_fields[0]; i++) {
        const edge_field *f = &edge_fields[i];
        double lo = limit_of[f->lo], hi = limit_of[f->hi];
        int lo_side = f->field != OSF_FIELD_V_I_MAX && f->field != OSF_FIELD_RHO_MAX;
        int hi_side = f->field != OSF_FIELD_V_I_MIN && f->field != OSF_FIELD_RHO_MIN;
        if (lo_side) {
            edge_expect(f, lo, f->open, "at lo");
            edge_expect(f, nextafter(lo, -INFINITY), 1, "one ulp below lo");
            edge_expect(f, nextafter(lo, INFINITY), 0, "one ulp above lo");
        }
        if (hi_side) {
            edge_expect(f, hi, 0, "at hi");
            edge_expect(f, nextafter(hi, -INFINITY), 0, "one ulp below hi");
            edge_expect(f, nextafter(hi, INFINITY), 1, "one ulp above hi");
        }
    }
    /* the envelope's order: v_i_min < v_i_max and rho_min < rho_max, strictly */
    {
        osf_diag d;
        osf_status st;
        st = load_patched(OSF_OFF_HF(OSF_HF_V_I_MAX), bits_of(base.v_i_min), &d);
        OSF_CHECK(st == OSF_E_FIELD_RANGE, "v_i_max = v_i_min (zero width): %s", osf_status_name(st));
        st = load_patched(OSF_OFF_HF(OSF_HF_V_I_MAX), bits_of(nextafter(base.v_i_min, INFINITY)), &d);
        OSF_CHECK(st != OSF_E_FIELD_RANGE, "v_i_max one ulp above v_i_min: %s", osf_status_name(st));
        st = load_patched(OSF_OFF_HF(OSF_HF_RHO_MAX), bits_of(base.rho_min), &d);
        OSF_CHECK(st == OSF_E_FIELD_RANGE, "rho_max = rho_min (zero width): %s", osf_status_name(st));
        st = load_patched(OSF_OFF_HF(OSF_HF_RHO_MAX), bits_of(nextafter(base.rho_min, INFINITY)), &d);
        OSF_CHECK(st != OSF_E_FIELD_RANGE, "rho_max one ulp above rho_min: %s", osf_status_name(st));
    }
}

/* rho_max exactly 1 kg/m^3 (2^30 in Q30, the fixed kind's density scale already at its
 * [2^30, 2^31) window, shift 0) predicts as the same table with a wider rho_max, at rho 1. */
static void rho_max_power_of_two(void)
{
    static osf_table ta, tb;
    static uint8_t img[OSF_IMAGE_MAX_BYTES];
    osfh_table t = base;
    osf_diag d;
    osf_input in;
    osf_result ra, rb;
    size_t len;
    t.rho_max = 1.0;
    len = osfh_image_encode(&t, img, sizeof img);
    OSF_CHECK(osf_table_load(img, len, &ta, &d) == OSF_OK, "rho_max 1 loads");
    t.rho_max = 1.3;
    len = osfh_image_encode(&t, img, sizeof img);
    OSF_CHECK(osf_table_load(img, len, &tb, &d) == OSF_OK, "rho_max 1.3 loads");
    in.v_i_mps = osfh_speed(100.0);
    in.rho_kgpm3 = osfh_density(1.0);
    in.gamma_from_vertical_rad = osfh_angle(0.0);
    OSF_CHECK(osf_predict(&ta, &in, &ra) == OSF_OK && osf_predict(&tb, &in, &rb) == OSF_OK,
              "predict at rho = rho_max = 1");
    OSF_CHECK(fabs(osfh_d_force(ra.envelope.max) / osfh_d_force(rb.envelope.max) - 1.0) < 1e-6 &&
                  fabs(osfh_d_ratio(ra.profile[0].z) - osfh_d_ratio(rb.profile[0].z)) < 1e-6,
              "rho_max 1 and 1.3 predict alike at rho 1: F_max %.9g %.9g",
              osfh_d_force(ra.envelope.max), osfh_d_force(rb.envelope.max));
}

/*
 * The load's Z guard with a member out. One profile (H n_fill 10, C_z 0.1, S 30 m^2, D_ref
 * 7 m), 300 kg a member, rho in [1.2, 1.3], v_i_min where the gravity term of Eq. 10 at
 * gamma 0 is G = 2.4: with all open Z_low = A - G, A = H n_fill C_z R_m(rho_min) = 0.658,
 * inside [-2, 1.2]; with one of N = 4 open R_m is 4 times smaller, Z_low = A / 4 - G =
 * -2.24 < -2. As a 1-member table (total 300 kg) it loads; as 4 members sharing 1200 kg
 * (the same 300 kg each) it is refused, OSF_E_ENVELOPE_Z naming profile 0; with v_i_min
 * raised so that G = 1.9 it loads, and one member open predicts Z >= -2 at the corner.
 */
static void z_guard_one_member_open(void)
{
    static osf_table tt;
    static uint8_t img[OSF_IMAGE_MAX_BYTES];
    osfh_table t = base;
    osf_diag d;
    osf_status st;
    osf_input in;
    osf_result r;
    size_t len;
    const double hn = 10.0, g = t.g, s15 = 30.0 * sqrt(30.0);
    double a, v_g24, v_g19;
    t.p[0].c_z = 0.1;
    t.total_mass = 300.0;
    t.rho_min = 1.2;
    t.rho_max = 1.3;
    a = hn * 0.1 * (1.2 * s15 / 300.0);
    v_g24 = sqrt(hn * g * 7.0 / 2.4);
    v_g19 = sqrt(hn * g * 7.0 / 1.9);
    t.v_i_min = v_g24;
    OSF_CHECK(a - 2.4 > -2.0 && a / 4.0 - 2.4 < -2.0, "the case as designed: A %.4g", a);
    st = load_of(&t, &d);
    OSF_CHECK(st == OSF_OK, "1 member, Z_low %.4g: loads (%s)", a - 2.4, osf_status_name(st));
    t.members = 4;
    t.total_mass = 1200.0;
    st = load_of(&t, &d);
    OSF_CHECK(st == OSF_E_ENVELOPE_Z && d.profile == 0,
              "4 members, one open Z_low %.4g: OSF_E_ENVELOPE_Z on profile 0 (%s, %d)",
              a / 4.0 - 2.4, osf_status_name(st), (int)d.profile);
    t.v_i_min = v_g19;
    len = osfh_image_encode(&t, img, sizeof img);
    st = osf_table_load(img, len, &tt, &d);
    OSF_CHECK(st == OSF_OK, "4 members, G 1.9: loads (%s)", osf_status_name(st));
    if (st != OSF_OK) return;
    in.v_i_mps = tt.v_i_min;
    in.rho_kgpm3 = tt.rho_min;
    in.gamma_from_vertical_rad = osfh_angle(0.0);
    st = osf_predict_cluster(&tt, &in, 1u, &r);
    OSF_CHECK(st == OSF_OK && osfh_d_ratio(r.profile[0].z) >= OSF_Z_HARD_MIN &&
                  fabs(osfh_d_ratio(r.profile[0].z) - (a / 4.0 - 1.9)) < 1e-4,
              "one of 4 open at the low corner: Z %.6g, want %.6g (Eq. 10)",
              osfh_d_ratio(r.profile[0].z), a / 4.0 - 1.9);
}

/*
 * The envelope's Z guard exactly at its closed bounds, Z_high = OSF_Z_HARD_MAX and Z_low =
 * OSF_Z_HARD_MIN, and one value beyond, on one-profile tables whose every factor is a power
 * of two but one, so Z at the corner is exact in every kind's arithmetic: gamma_max = pi/2
 * (cos 0, so Z_high = k_zr rho_max), S = 16 (S^1.5 = 64), H n_fill = 8, m = 2048 kg (1/m =
 * 2^-11), g = 8, v_i_min = 32 m/s. Z_high: C_z = 4 x 1.2 gives k_zr rho_max = 1.2 in the
 * kind's own type (the bound itself); Z_low: C_z = 4 (k_zr = 1), rho_min = 1/8 and D_ref =
 * 34 give 1/8 - 64 x 34 / 1024 = -2. The fixed kind decides Z_high against 1.2 rounded to
 * its Q26, 80530637 / 2^26 (osf_fixed.h): C_z = 4 x that bound is accepted by it and one
 * binary64 ulp more refused, while the double kind refuses both (above 1.2) and the float
 * kind accepts both (C_z rounds to the binary32 4.8f, as for 1.2). The fixed kind's R_m at
 * rho_max bound (OSF_LIM_R_M_MAX,
 * a fixed-only limit) at 10 exactly: 1/m = 5/32, S = 16, rho_max = 1.
 */
static osfh_table edge_table(double c_z, double d_ref, double rho_min)
{
    osfh_table t = base;
    t.gamma_max = OSF_LIM_GAMMA_MAX;
    t.total_mass = 2048.0;
    t.g = 8.0;
    t.v_i_min = 32.0;
    t.rho_min = rho_min;
    t.rho_max = 1.0;
    t.p[0].s = 16.0;
    t.p[0].h = 0.5;
    t.p[0].n_fill = 16.0;
    t.p[0].i_chute = 2.0;
    t.p[0].c_z = c_z;
    t.p[0].d_ref = d_ref;
    return t;
}

static void z_guard_edges(void)
{
    const double over_f = (double)nextafterf(1.2f, 2.0f); /* the next binary32 above 1.2 */
    const double d_over_f = (double)nextafterf(34.0f, 35.0f);
    /* the fixed kind's bound: 1.2 in Q26, round(1.2 x 2^26) = round(80530636.8) = 80530637,
       3.0e-9 above 1.2 (exact in binary64: 27 bits) */
    const double z_max_q26 = 80530637.0 / 67108864.0;
    osfh_table t;
    osf_diag d;
    osf_status st;
    size_t i;
    const struct {
        const char *what;
        double c_z, d_ref, rho_min;
        int refused_double, refused_float, refused_fixed;
    } cases[] = {
        {"Z_high = 1.2: the bound", 4.0 * 1.2, 7.0, 0.1, 0, 0, 0},
        {"Z_high one binary64 ulp above 1.2", nextafter(4.0 * 1.2, 5.0), 7.0, 0.1, 1, 0, 0},
        {"Z_high one binary32 ulp above 1.2", 4.0 * over_f, 7.0, 0.1, 1, 1, 1},
        {"Z_high = 80530637 / 2^26: the fixed kind's bound", 4.0 * z_max_q26, 7.0, 0.1, 1, 0, 0},
        {"Z_high one binary64 ulp above the fixed kind's bound", nextafter(4.0 * z_max_q26, 5.0),
         7.0, 0.1, 1, 0, 1},
        {"Z_low = -2: the bound", 4.0, 34.0, 0.125, 0, 0, 0},
        {"Z_low one binary64 ulp of D_ref below -2", 4.0, nextafter(34.0, 35.0), 0.125, 1, 0, 1},
        {"Z_low one binary32 ulp of D_ref below -2", 4.0, d_over_f, 0.125, 1, 1, 1},
    };
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
#if defined(OSF_NUMERIC_DOUBLE)
        const int refused = cases[i].refused_double;
#elif defined(OSF_NUMERIC_FLOAT)
        const int refused = cases[i].refused_float;
#else
        const int refused = cases[i].refused_fixed;
#endif
        t = edge_table(cases[i].c_z, cases[i].d_ref, cases[i].rho_min);
        st = load_of(&t, &d);
        OSF_CHECK(refused ? (st == OSF_E_ENVELOPE_Z && d.profile == 0) : st == OSF_OK,
                  "%s: %s, want %s", cases[i].what, osf_status_name(st),
                  refused ? "OSF_E_ENVELOPE_Z" : "OSF_OK");
    }
    /* R_m at rho_max = 64 x 5/32 x 1 = 10: inside in every kind; one ulp of 1/m above
       it, refused by the fixed kind only (its own range), accepted by the real kinds */
    t = edge_table(0.01, 7.0, 0.1);
    t.total_mass = 6.4; /* 1/m = 0.15625 exactly, as the encoder rounds it */
    t.p[0].h = 0.1;
    t.p[0].n_fill = 1.0;
    t.p[0].i_chute = 0.5; /* the Eq. 8 prefactor above the fixed kind's 0.01 */
    st = load_of(&t, &d);
    OSF_CHECK(st == OSF_OK, "R_m at rho_max = 10: %s (field %s), want OSF_OK",
              osf_status_name(st), osf_field_name(d.field));
    t.rho_max = nextafter(1.0, 2.0);
    st = load_of(&t, &d);
#if defined(OSF_NUMERIC_FIXED)
    OSF_CHECK(st == OSF_E_ENVELOPE_Z, "R_m at rho_max just above 10: %s, want OSF_E_ENVELOPE_Z",
              osf_status_name(st));
#else
    OSF_CHECK(st == OSF_OK, "R_m at rho_max just above 10: %s, want OSF_OK (a fixed-only limit)",
              osf_status_name(st));
#endif
}

/*
 * The fixed kind's own bounds on its kernel constants (range table, docs/numeric-kinds.md),
 * decided exactly on the image's binary64 values: accepted at the bound itself, refused one
 * binary64 ulp above it (by the fixed kind only: the real kinds have no such bound).
 *   H n_fill C_z <= 64: H = 4, n_fill = 16 (H n_fill = 64, exact) and C_z = 1 give 64
 *     exactly; C_z = 1 + 2^-52 gives 64 + 2^-46, refused as OSF_FIELD_HN. Z stays far
 *     inside [-2, 1.2] (S = 10, 1e5 kg, V_i in [200, 300], D_ref = 10: |Z| < 0.2).
 *   the C_z term of Z at rho_max, A = H n_fill C_z S^1.5 rho_max / m <= 16: H n_fill = 8,
 *     C_z = 1, S = 16 (S^1.5 = 64), m = 32 kg (1/m = 2^-5), rho_max = 1 give 8 x 64 / 32 = 16
 *     exactly; rho_max = 1 + 2^-52 gives 16 + 2^-48, refused as OSF_E_ENVELOPE_Z. Gravity
 *     holds Z in range (Eq. 10): gamma_max = 0, g = 8, D_ref = 64, V_i in [16, 16.5], so
 *     k_zg1 = 8 x 8 x 64 / 16^2 = 16 and, with rho_min = 15/16, Z_high = 16 - 16 (16/16.5)^2
 *     = 0.955 and Z_low = 15 - 16 = -1.
 */
static void fixed_kernel_bounds_exact(void)
{
    osfh_table t;
    osf_diag d;
    osf_status st;
    double z_hi, z_lo;
    /* H n_fill C_z = 64 */
    t = base;
    t.total_mass = 1e5;
    t.v_i_min = 200.0;
    t.v_i_max = 300.0;
    t.p[0].s = 10.0;
    t.p[0].d_ref = 10.0;
    t.p[0].h = 4.0;
    t.p[0].n_fill = 16.0;
    t.p[0].c_z = 1.0;
    st = load_of(&t, &d);
    OSF_CHECK(st == OSF_OK, "H n_fill C_z = 64 exactly: %s %s, want OSF_OK", osf_status_name(st),
              osf_field_name(d.field));
    t.p[0].c_z = nextafter(1.0, 2.0);
    st = load_of(&t, &d);
#if defined(OSF_NUMERIC_FIXED)
    OSF_CHECK(st == OSF_E_FIELD_RANGE && d.field == OSF_FIELD_HN && d.profile == 0,
              "fixed: H n_fill C_z = 64 + 2^-46 refused on hn: %s %s", osf_status_name(st),
              osf_field_name(d.field));
#else
    OSF_CHECK(st == OSF_OK, "H n_fill C_z = 64 + 2^-46 accepted: %s %s", osf_status_name(st),
              osf_field_name(d.field));
#endif
    /* A = k_zr rho_max = 16 */
    t = base;
    t.total_mass = 32.0;
    t.g = 8.0;
    t.v_i_min = 16.0;
    t.v_i_max = 16.5;
    t.rho_min = 0.9375;
    t.rho_max = 1.0;
    t.gamma_max = 0.0;
    t.p[0].s = 16.0;
    t.p[0].d_ref = 64.0;
    t.p[0].h = 0.5;
    t.p[0].n_fill = 16.0;
    t.p[0].c_z = 1.0;
    z_hi = 16.0 - 16.0 * (16.0 / 16.5) * (16.0 / 16.5);
    z_lo = 15.0 - 16.0;
    OSF_CHECK(z_hi < 1.0 && z_lo > -1.5, "the case as designed: Z in [%.4g, %.4g]", z_lo, z_hi);
    st = load_of(&t, &d);
    OSF_CHECK(st == OSF_OK, "C_z term of Z = 16 exactly: %s %s, want OSF_OK", osf_status_name(st),
              osf_field_name(d.field));
    t.rho_max = nextafter(1.0, 2.0);
    st = load_of(&t, &d);
#if defined(OSF_NUMERIC_FIXED)
    OSF_CHECK(st == OSF_E_ENVELOPE_Z && d.profile == 0,
              "fixed: C_z term of Z = 16 + 2^-48 refused: %s (profile %d)", osf_status_name(st),
              (int)d.profile);
#else
    OSF_CHECK(st == OSF_OK, "C_z term of Z = 16 + 2^-48 accepted: %s %s", osf_status_name(st),
              osf_field_name(d.field));
#endif
}

/* The image's CRC-32 (docs/table-format.md): the catalogue check value of CRC-32/ISO-HDLC
 * (0xCBF43926 for the ASCII bytes "123456789"), the empty input, and every length up to 300
 * bytes of pseudo-random data against the host encoder's bitwise CRC (lib/osfh_bytes.h),
 * an independent implementation of the same polynomial. */
static void crc32_reference(void)
{
    static const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    uint8_t buf[300];
    uint32_t rng = 12345u;
    size_t n, bad = 0;
    OSF_CHECK(osf__crc32(check, sizeof check) == 0xCBF43926u, "crc32: check value %08X",
              (unsigned)osf__crc32(check, sizeof check));
    OSF_CHECK(osf__crc32(check, 0u) == 0u, "crc32: empty input");
    for (n = 0; n < sizeof buf; n++) {
        rng = rng * 1103515245u + 12345u;
        buf[n] = (uint8_t)(rng >> 16);
    }
    for (n = 0; n <= sizeof buf; n++) {
        if (osf__crc32(buf, n) != osfh_crc32(buf, n)) {
            bad++;
        }
    }
    OSF_CHECK(bad == 0u, "crc32: %u of %u lengths differ from the bitwise CRC", (unsigned)bad,
              (unsigned)sizeof buf + 1u);
}

int main(void)
{
    crc32_reference();
    validator();
    rho_max_power_of_two();
    z_guard_one_member_open();
    z_guard_edges();
    fixed_kernel_bounds_exact();
    limit_edges();
    return osf_test_end("test_load_limits");
}

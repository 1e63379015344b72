/*
 * osf_table.c - table image validation and decode (README "Table image").
 * Any failure leaves the caller's table zeroed (invalid) and names what failed.
 */
#include "osf_internal.h"

/* Header byte offsets. */
#define H_MAGIC 0u
#define H_VERSION 4u
#define H_UNITS 6u
#define H_COUNT 8u
#define H_LENGTH 12u
#define H_STAGE 16u
#define H_F64 32u /* 13 binary64 fields, in osf_field order OSF_FIELD_G.. */
#define H_F64_COUNT 13u
/* Profile byte offsets, relative to the record. */
#define P_TEST 0u
#define P_MEMBER OSF_NAME_LEN
#define P_F64 (2u * OSF_NAME_LEN)

OSF_STATIC_ASSERT(H_F64 + 8u * H_F64_COUNT == OSF_IMAGE_HEADER_BYTES, header_layout);
OSF_STATIC_ASSERT(OSF_FIELD_GAMMA_MAX - OSF_FIELD_G + 1 == (int)H_F64_COUNT, header_fields);
OSF_STATIC_ASSERT(OSF_FIELD_HN - OSF_FIELD_H + 1 == (int)OSF_IMAGE_PROFILE_F64, profile_fields);
OSF_STATIC_ASSERT(OSF_MAX_PROFILES >= 1 && OSF_MAX_PROFILES <= 1024, max_profiles);
OSF_STATIC_ASSERT(OSF_IMAGE_MAX_BYTES < 0x7FFFFFFFu, image_size);

osf_field osf__field_at(osf_field first, uint32_t i)
{
    return (osf_field)((uint32_t)first + i);
}

OSF_NOINLINE static void set_diag(osf_diag *diag, osf_field field, int32_t profile,
                                  uint32_t offset)
{
    if (diag != NULL) {
        diag->field = field;
        diag->profile = profile;
        diag->offset = offset;
    }
}

static void zero_table(osf_table *t)
{
    uint8_t *p = (uint8_t *)t;
    size_t i;
    for (i = 0u; i < sizeof(*t); i++) {
        p[i] = 0u;
    }
}

/* A name field: printable ASCII, NUL terminated, NUL padded. */
OSF_NOINLINE static bool name_ok(const uint8_t *src, char *dst)
{
    bool ended = false;
    uint32_t i;
    for (i = 0u; i < OSF_NAME_LEN; i++) {
        uint8_t c = src[i];
        if (c == 0u) {
            ended = true;
        } else if (ended || c < 0x20u || c > 0x7Eu) {
            return false;
        } else {
            /* printable byte before the terminator */
        }
        dst[i] = (char)c;
    }
    return ended;
}

/* ---------------------------------------------------------------------------------
 * Kind-specific part (double, float): decode and range-check the binary64 fields, derive
 * the kernel constants. The fixed kind's versions are in osf_table_fixed.c, with its
 * limits from the range table of osf_fixed.h.
 * ------------------------------------------------------------------------------- */
#if !defined(OSF_NUMERIC_FIXED)

typedef struct {
    osf_param lo;
    osf_param hi;
    bool lo_open; /* value must be > lo (else >= lo) */
} range;

/* Physical ranges of the header fields, in osf_field order from OSF_FIELD_G. */
static const range header_range[H_F64_COUNT] = {
    {OSF_R(OSF_LIM_G_MIN), OSF_R(OSF_LIM_G_MAX), false},
    {OSF_R(OSF_LIM_MASS_MIN), OSF_R(OSF_LIM_MASS_MAX), false},
    {OSF_R(1.0) / OSF_R(OSF_LIM_MASS_MAX), OSF_R(1.0) / OSF_R(OSF_LIM_MASS_MIN), false},
    {OSF_R(0.0), OSF_R(OSF_LIM_R_M_MAX), true},     /* rm_cutoff */
    {OSF_R(0.0), OSF_R(1.0), true},                 /* rm_ext_lo factor */
    {OSF_R(1.0), OSF_R(100.0), false},              /* rm_ext_hi factor */
    {OSF_R(OSF_Z_HARD_MIN), OSF_R(0.0), false},     /* z_fit_min */
    {OSF_R(0.0), OSF_R(OSF_Z_HARD_MAX), true},      /* z_fit_max */
    {OSF_R(OSF_LIM_V_I_MIN), OSF_R(OSF_LIM_V_I_MAX), false},
    {OSF_R(OSF_LIM_V_I_MIN), OSF_R(OSF_LIM_V_I_MAX), false},
    {OSF_R(OSF_LIM_RHO_MIN), OSF_R(OSF_LIM_RHO_MAX), false},
    {OSF_R(OSF_LIM_RHO_MIN), OSF_R(OSF_LIM_RHO_MAX), false},
    {OSF_R(0.0), OSF_R(OSF_LIM_GAMMA_MAX), false},
};

/* Physical ranges of the profile fields, in osf_field order from OSF_FIELD_H. */
static const range profile_range[OSF_IMAGE_PROFILE_F64] = {
    {OSF_R(OSF_LIM_H_MIN), OSF_R(OSF_LIM_H_MAX), false},
    {OSF_R(OSF_LIM_D_REF_MIN), OSF_R(OSF_LIM_D_REF_MAX), false},
    {OSF_R(OSF_LIM_S_MIN), OSF_R(OSF_LIM_S_MAX), false},
    {OSF_R(OSF_LIM_N_FILL_MIN), OSF_R(OSF_LIM_N_FILL_MAX), false},
    {OSF_R(OSF_LIM_I_MIN), OSF_R(OSF_LIM_I_MAX), false},
    {OSF_R(OSF_LIM_C_Z_MIN), OSF_R(OSF_LIM_C_Z_MAX), false},
    {OSF_R(0.0), OSF_R(OSF_LIM_S_FB_MAX), false},
    {OSF_R(0.0), OSF_R(OSF_LIM_I_MAX), false},
    {OSF_R(0.0), OSF_R(OSF_LIM_R_M_MAX), true},            /* r_m_test */
    {OSF_R(OSF_LIM_V_I_MIN), OSF_R(OSF_LIM_V_I_MAX), false}, /* v_i_test */
    {OSF_R(0.0), OSF_R(OSF_LIM_C_K_MAX), true},            /* c_k_test */
    {OSF_R(0.0), OSF_R(1.0), false},                       /* cos_gamma_test */
    {OSF_R(0.0), OSF_R(OSF_LIM_S_MAX), true},              /* sqrt_s: consistency checked */
    {OSF_R(0.0), OSF_R(OSF_LIM_S_MAX) * OSF_R(OSF_LIM_S_MAX), true}, /* s_1p5 */
    {OSF_R(0.0), OSF_R(OSF_LIM_C_K_MAX), true},            /* ck_prefactor */
    {OSF_R(0.0), OSF_R(OSF_LIM_H_MAX) * OSF_R(OSF_LIM_N_FILL_MAX), true}, /* hn */
};

/* Decode and range-check one binary64 field. */
static osf_status field(const uint8_t *img, uint32_t off, const range *r, osf_param *out)
{
    uint64_t bits = osf__rd_u64(img + off);
    osf_param v;
    bool ok;
    if (osf__f64_is_nonfinite(bits)) {
        return OSF_E_FIELD_NOT_FINITE;
    }
    v = osf__f64_decode(bits);
    ok = r->lo_open ? (v > r->lo) : (v >= r->lo);
    if (!ok || !(v <= r->hi)) {
        return OSF_E_FIELD_RANGE;
    }
    *out = v;
    return OSF_OK;
}

static bool close_rel(osf_param a, osf_param b)
{
    osf_param d = a - b;
    osf_param m = (b < OSF_R(0.0)) ? -b : b;
    if (d < OSF_R(0.0)) {
        d = -d;
    }
    return d <= OSF_R(OSF_KIND_RTOL) * m;
}

/* Z at the corners of the envelope: Z rises with rho and V_i, falls with cos(gamma). */
static bool envelope_z_ok(const osf_table *t, const osf_profile *p)
{
    osf_param u_min = osf_cos(t->gamma_max) / (t->v_i_max * t->v_i_max);
    osf_param u_max = OSF_R(1.0) / (t->v_i_min * t->v_i_min);
    osf_param z_hi = p->k_zr * t->rho_max - p->k_zg * u_min;
    osf_param z_lo = p->k_zr * t->rho_min - p->k_zg * u_max;
    return z_lo >= OSF_R(OSF_Z_HARD_MIN) && z_hi <= OSF_R(OSF_Z_HARD_MAX);
}

/* Check n binary64 fields (finite, in range); *bad_index names the first that fails. */
static osf_status check_fields(const uint8_t *f64, const range *r, uint32_t n,
                               uint32_t *bad_index)
{
    uint32_t i;
    for (i = 0u; i < n; i++) {
        osf_param v;
        osf_status st = field(f64, 8u * i, &r[i], &v);
        if (st != OSF_OK) {
            *bad_index = i;
            return st;
        }
    }
    return OSF_OK;
}

/* Field i of a block that check_fields accepted (decoded again: no staging array). */
static osf_param dec(const uint8_t *f64, uint32_t i)
{
    return osf__f64_decode(osf__rd_u64(f64 + 8u * i));
}

osf_status osf__load_header_fields(const uint8_t *f64, osf_table *t, osf_field *bad)
{
    uint32_t bi = 0u;
    osf_status st = check_fields(f64, header_range, H_F64_COUNT, &bi);
    if (st != OSF_OK) {
        *bad = osf__field_at(OSF_FIELD_G, bi);
        return st;
    }
    t->g = dec(f64, 0u);
    t->mass = dec(f64, 1u);
    t->inv_mass = dec(f64, 2u);
    t->rm_cutoff = dec(f64, 3u);
    t->rm_lo = dec(f64, 4u); /* factors until the profiles give the tested range */
    t->rm_hi = dec(f64, 5u);
    t->z_fit_min = dec(f64, 6u);
    t->z_fit_max = dec(f64, 7u);
    t->v_i_min = dec(f64, 8u);
    t->v_i_max = dec(f64, 9u);
    t->rho_min = dec(f64, 10u);
    t->rho_max = dec(f64, 11u);
    t->gamma_max = dec(f64, 12u);
    if (!close_rel(t->mass * t->inv_mass, OSF_R(1.0))) {
        *bad = OSF_FIELD_INV_MASS;
        return OSF_E_FIELD_DERIVED;
    }
    if (!(t->v_i_min < t->v_i_max)) {
        *bad = OSF_FIELD_V_I_MAX;
        return OSF_E_FIELD_RANGE;
    }
    if (!(t->rho_min < t->rho_max)) {
        *bad = OSF_FIELD_RHO_MAX;
        return OSF_E_FIELD_RANGE;
    }
    return OSF_OK;
}

osf_status osf__load_profile_fields(const uint8_t *f64, osf_profile *p, osf_field *bad)
{
    uint32_t bi = 0u;
    osf_status st = check_fields(f64, profile_range, OSF_IMAGE_PROFILE_F64, &bi);

    if (st != OSF_OK) {
        *bad = osf__field_at(OSF_FIELD_H, bi);
        return st;
    }
    p->h = dec(f64, 0u);
    p->d_ref = dec(f64, 1u);
    p->s = dec(f64, 2u);
    p->n_fill = dec(f64, 3u);
    p->i_chute = dec(f64, 4u);
    p->c_z = dec(f64, 5u);
    p->s_fb = dec(f64, 6u);
    p->i_fb = dec(f64, 7u);
    p->r_m_test = dec(f64, 8u);
    p->v_i_test = dec(f64, 9u);
    p->c_k_test = dec(f64, 10u);
    p->cos_gamma_test = dec(f64, 11u);
    return OSF_OK;
}

/* The precomputed fields 12..15 against their sources (the decoded p). */
osf_field osf__load_profile_derived(const uint8_t *f64, const osf_profile *p)
{
    osf_param sqrt_s = dec(f64, 12u);
    osf_param ck_ref;
    if (!close_rel(sqrt_s * sqrt_s, p->s)) {
        return OSF_FIELD_SQRT_S;
    }
    if (!close_rel(dec(f64, 13u), p->s * sqrt_s)) {
        return OSF_FIELD_S_1P5;
    }
    if (!close_rel(dec(f64, 15u), p->h * p->n_fill)) {
        return OSF_FIELD_HN;
    }
    ck_ref = (OSF_R(2.0) * sqrt_s / p->d_ref - p->s_fb * p->i_fb / p->s) * p->c_z / p->i_chute;
    if (!close_rel(dec(f64, 14u), ck_ref)) {
        return OSF_FIELD_CK_PREFACTOR;
    }
    return OSF_FIELD_NONE;
}

/* Kernel constants from the checked fields, then the envelope's Z. */
osf_status osf__load_profile_kernel(const uint8_t *hdr_f64, const uint8_t *f64,
                                    const osf_table *t, osf_profile *p, osf_field *bad)
{
    osf_param hn = dec(f64, 15u);
    (void)hdr_f64; /* double/float: t holds the header in the kind's own type */
    p->k_rm = dec(f64, 13u) * t->inv_mass;
    p->k_zc = hn * p->c_z;
    p->k_zr = p->k_zc * p->k_rm;
    p->k_zg = hn * t->g * p->d_ref;
    p->k_ck = dec(f64, 14u);
    p->k_f = OSF_R(0.5) * p->s;
    if (!envelope_z_ok(t, p)) {
        *bad = OSF_FIELD_NONE; /* OSF_E_ENVELOPE_Z names no field */
        return OSF_E_ENVELOPE_Z;
    }
    return OSF_OK;
}

void osf__load_rm_range(const uint8_t *f64, osf_table *t)
{
    osf_param lo_factor = t->rm_lo; /* the header hook left the factors here */
    osf_param hi_factor = t->rm_hi;
    osf_param rm_min;
    osf_param rm_max;
    uint32_t i;
    (void)f64;
    rm_min = t->profile[0].r_m_test;
    rm_max = rm_min;
    for (i = 1u; i < t->count; i++) {
        osf_param r = t->profile[i].r_m_test;
        rm_min = (r < rm_min) ? r : rm_min;
        rm_max = (r > rm_max) ? r : rm_max;
    }
    t->rm_lo = lo_factor * rm_min;
    t->rm_hi = hi_factor * rm_max;
}

#endif /* !OSF_NUMERIC_FIXED */

static osf_status load_header(const uint8_t *img, size_t len, osf_table *t, osf_diag *diag)
{
    uint32_t count;

    if (len < (size_t)OSF_IMAGE_HEADER_BYTES) {
        set_diag(diag, OSF_FIELD_NONE, -1, 0u);
        return OSF_E_IMAGE_SHORT;
    }
    if (img[0] != (uint8_t)'O' || img[1] != (uint8_t)'S' || img[2] != (uint8_t)'F' ||
        img[3] != (uint8_t)'T') {
        set_diag(diag, OSF_FIELD_NONE, -1, H_MAGIC);
        return OSF_E_IMAGE_MAGIC;
    }
    if (osf__rd_u16(img + H_VERSION) != OSF_IMAGE_VERSION) {
        set_diag(diag, OSF_FIELD_NONE, -1, H_VERSION);
        return OSF_E_IMAGE_VERSION;
    }
    count = osf__rd_u32(img + H_COUNT);
    {
        uint32_t declared = osf__rd_u32(img + H_LENGTH);
        if ((size_t)declared > len) {
            set_diag(diag, OSF_FIELD_NONE, -1, H_LENGTH);
            return OSF_E_IMAGE_SHORT;
        }
        if ((size_t)declared != len || declared < OSF_IMAGE_BYTES(0u) ||
            (declared - OSF_IMAGE_BYTES(0u)) % OSF_IMAGE_PROFILE_BYTES != 0u ||
            (declared - OSF_IMAGE_BYTES(0u)) / OSF_IMAGE_PROFILE_BYTES != count) {
            set_diag(diag, OSF_FIELD_NONE, -1, H_LENGTH);
            return OSF_E_IMAGE_LENGTH;
        }
        if (osf__crc32(img, declared - OSF_IMAGE_CRC_BYTES) !=
            osf__rd_u32(img + declared - OSF_IMAGE_CRC_BYTES)) {
            set_diag(diag, OSF_FIELD_NONE, -1, declared - OSF_IMAGE_CRC_BYTES);
            return OSF_E_IMAGE_CRC;
        }
    }
    if (count == 0u || count > (uint32_t)OSF_MAX_PROFILES) {
        set_diag(diag, OSF_FIELD_NONE, -1, H_COUNT);
        return OSF_E_IMAGE_COUNT;
    }
    t->units = osf__rd_u16(img + H_UNITS);
    if (t->units > 1u) {
        set_diag(diag, OSF_FIELD_NONE, -1, H_UNITS);
        return OSF_E_IMAGE_UNITS;
    }
    if (!name_ok(img + H_STAGE, t->stage)) {
        set_diag(diag, OSF_FIELD_NONE, -1, H_STAGE);
        return OSF_E_IMAGE_NAME;
    }
    t->count = count;
    {
        osf_field bad = OSF_FIELD_NONE;
        osf_status st = osf__load_header_fields(img + H_F64, t, &bad);
        if (st != OSF_OK) {
            set_diag(diag, bad, -1, H_F64 + 8u * ((uint32_t)bad - (uint32_t)OSF_FIELD_G));
            return st;
        }
    }
    return OSF_OK;
}

static osf_status load_profile(const uint8_t *image, uint32_t rec_off, int32_t index,
                               osf_table *t, osf_diag *diag)
{
    const uint8_t *rec = image + rec_off;
    osf_profile *p = &t->profile[index];

    if (!name_ok(rec + P_TEST, p->test)) {
        set_diag(diag, OSF_FIELD_NONE, index, rec_off + P_TEST);
        return OSF_E_IMAGE_NAME;
    }
    if (!name_ok(rec + P_MEMBER, p->member)) {
        set_diag(diag, OSF_FIELD_NONE, index, rec_off + P_MEMBER);
        return OSF_E_IMAGE_NAME;
    }
    {
        osf_field bad = OSF_FIELD_NONE;
        osf_status st = osf__load_profile_fields(rec + P_F64, p, &bad);
        if (st == OSF_OK) {
            bad = osf__load_profile_derived(rec + P_F64, p);
            st = (bad == OSF_FIELD_NONE) ? OSF_OK : OSF_E_FIELD_DERIVED;
        }
        if (st == OSF_OK) {
            st = osf__load_profile_kernel(image + H_F64, rec + P_F64, t, p, &bad);
        }
        if (st != OSF_OK) {
            /* OSF_E_ENVELOPE_Z names no field: the record's offset */
            uint32_t at = (bad == OSF_FIELD_NONE)
                              ? rec_off
                              : rec_off + P_F64 + 8u * ((uint32_t)bad - (uint32_t)OSF_FIELD_H);
            set_diag(diag, bad, index, at);
            return st;
        }
    }
    return OSF_OK;
}

osf_status osf_table_load(const uint8_t *image, size_t image_len, osf_table *table,
                          osf_diag *diag)
{
    osf_status st;
    int32_t i;

    set_diag(diag, OSF_FIELD_NONE, -1, 0u);
    if (table == NULL) {
        return OSF_E_NULL;
    }
    zero_table(table);
    if (image == NULL) {
        return OSF_E_NULL;
    }
    st = load_header(image, image_len, table, diag);
    if (st != OSF_OK) {
        zero_table(table);
        return st;
    }
    for (i = 0; i < (int32_t)table->count; i++) {
        uint32_t off = OSF_IMAGE_HEADER_BYTES + (uint32_t)i * OSF_IMAGE_PROFILE_BYTES;
        st = load_profile(image, off, i, table, diag);
        if (st != OSF_OK) {
            zero_table(table);
            return st;
        }
    }
    osf__load_rm_range(image + H_F64, table);
    table->magic_ok = OSF_TABLE_VALID;
    return OSF_OK;
}

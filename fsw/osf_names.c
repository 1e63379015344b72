/*
 * osf_names.c - stable names of statuses and fields (for logs, tools, tests).
 *
 * Each list is one string of NUL-terminated names in enum order (no pointer table: 4 bytes
 * a name saved in flash); the name of entry i is found by counting terminators, a loop
 * bounded by the string's size. tests/test_fsw.c checks every name against its enum.
 */
#include "osf_internal.h"

static const char status_text[] =
    "OSF_OK\0" "OSF_E_NULL\0" "OSF_E_IMAGE_SHORT\0" "OSF_E_IMAGE_MAGIC\0"
    "OSF_E_IMAGE_VERSION\0" "OSF_E_IMAGE_LENGTH\0" "OSF_E_IMAGE_CRC\0" "OSF_E_IMAGE_COUNT\0"
    "OSF_E_IMAGE_UNITS\0" "OSF_E_IMAGE_NAME\0" "OSF_E_FIELD_NOT_FINITE\0"
    "OSF_E_FIELD_RANGE\0" "OSF_E_FIELD_DERIVED\0" "OSF_E_ENVELOPE_Z\0"
    "OSF_E_TABLE_INVALID\0" "OSF_E_V_I_NOT_FINITE\0" "OSF_E_V_I_RANGE\0"
    "OSF_E_RHO_NOT_FINITE\0" "OSF_E_RHO_RANGE\0" "OSF_E_GAMMA_NOT_FINITE\0"
    "OSF_E_GAMMA_RANGE\0" "OSF_E_R_M_NOT_FINITE\0" "OSF_E_R_M_RANGE\0" "OSF_E_Z_RANGE\0"
    "OSF_E_INDEX\0";

static const char field_text[] =
    "none\0" "g\0" "mass\0" "inv_mass\0" "rm_cutoff\0" "rm_ext_lo\0" "rm_ext_hi\0"
    "z_fit_min\0" "z_fit_max\0" "v_i_min\0" "v_i_max\0" "rho_min\0" "rho_max\0"
    "gamma_max\0" "h\0" "d_ref\0" "s\0" "n_fill\0" "i_chute\0" "c_z\0" "s_fb\0" "i_fb\0"
    "r_m_test\0" "v_i_test\0" "c_k_test\0" "cos_gamma_test\0" "sqrt_s\0" "s_1p5\0"
    "ck_prefactor\0" "hn\0";

/* The i-th NUL-terminated name of text (size bytes, count names), or "?" past the end.
 * The whole string is scanned (a fixed bound, no early exit): diagnostics only. */
static const char *nth_name(const char *text, size_t size, uint32_t count, uint32_t i)
{
    const char *name = text;
    uint32_t n = 0u;
    size_t k;
    if (i >= count) {
        return "?";
    }
    for (k = 0u; k + 1u < size; k++) {
        if (text[k] == '\0') {
            n++;
            name = (n == i) ? &text[k + 1u] : name;
        }
    }
    return name;
}

const char *osf_status_name(osf_status status)
{
    return nth_name(status_text, sizeof(status_text), (uint32_t)OSF_STATUS_COUNT,
                    (uint32_t)status);
}

const char *osf_field_name(osf_field field)
{
    return nth_name(field_text, sizeof(field_text), (uint32_t)OSF_FIELD_COUNT,
                    (uint32_t)field);
}

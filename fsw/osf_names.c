/*
 * osf_names.c - stable names of statuses and fields (for logs, tools, tests).
 */
#include "osf_internal.h"

static const char *const status_names[OSF_STATUS_COUNT] = {
    "OSF_OK",
    "OSF_E_NULL",
    "OSF_E_IMAGE_SHORT",
    "OSF_E_IMAGE_MAGIC",
    "OSF_E_IMAGE_VERSION",
    "OSF_E_IMAGE_LENGTH",
    "OSF_E_IMAGE_CRC",
    "OSF_E_IMAGE_COUNT",
    "OSF_E_IMAGE_UNITS",
    "OSF_E_IMAGE_NAME",
    "OSF_E_FIELD_NOT_FINITE",
    "OSF_E_FIELD_RANGE",
    "OSF_E_FIELD_DERIVED",
    "OSF_E_ENVELOPE_Z",
    "OSF_E_TABLE_INVALID",
    "OSF_E_V_I_NOT_FINITE",
    "OSF_E_V_I_RANGE",
    "OSF_E_RHO_NOT_FINITE",
    "OSF_E_RHO_RANGE",
    "OSF_E_GAMMA_NOT_FINITE",
    "OSF_E_GAMMA_RANGE",
    "OSF_E_R_M_NOT_FINITE",
    "OSF_E_R_M_RANGE",
    "OSF_E_Z_RANGE",
    "OSF_E_INDEX",
};

static const char *const field_names[OSF_FIELD_COUNT] = {
    "none",
    "g", "mass", "inv_mass", "rm_cutoff", "rm_ext_lo", "rm_ext_hi", "z_fit_min",
    "z_fit_max", "v_i_min", "v_i_max", "rho_min", "rho_max", "gamma_max",
    "h", "d_ref", "s", "n_fill", "i_chute", "c_z", "s_fb", "i_fb", "r_m_test", "v_i_test",
    "c_k_test", "cos_gamma_test", "sqrt_s", "s_1p5", "ck_prefactor", "hn",
};

OSF_STATIC_ASSERT(sizeof(status_names) / sizeof(status_names[0]) == (size_t)OSF_STATUS_COUNT,
                  status_names_complete);
OSF_STATIC_ASSERT(sizeof(field_names) / sizeof(field_names[0]) == (size_t)OSF_FIELD_COUNT,
                  field_names_complete);

const char *osf_status_name(osf_status status)
{
    uint32_t i = (uint32_t)status;
    return (i < (uint32_t)OSF_STATUS_COUNT) ? status_names[i] : "?";
}

const char *osf_field_name(osf_field field)
{
    uint32_t i = (uint32_t)field;
    return (i < (uint32_t)OSF_FIELD_COUNT) ? field_names[i] : "?";
}

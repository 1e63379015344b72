/**
 * @file osf.h
 * @brief osf public API: onboard prediction of parachute-cluster peak opening loads.
 *
 * At line stretch the caller passes the measured speed V_i, air density rho and flight
 * angle gamma (measured FROM THE LOCAL VERTICAL: 0 = falling straight down, pi/2 =
 * flying horizontally; this is NOT the flight-path angle above the horizon). osf
 * evaluates every opening profile of a table through Eqs. 1, 2, 8, 9 and 10 of the
 * source paper and returns each profile's predicted peak member load with the
 * envelope (max, min, mean) over profiles.
 *
 * Memory: the caller owns everything (osf_table, osf_result); osf never allocates.
 * Cost: one call is O(profile count), no data-dependent loops, no recursion.
 * Units: SI at the API (m/s, kg/m^3, rad, N). The table carries SI values.
 *
 * Numeric kind (compile time, exactly one): OSF_NUMERIC_DOUBLE, OSF_NUMERIC_FLOAT,
 * OSF_NUMERIC_FIXED. The quantity types below (osf_speed, ...) follow the kind; in the
 * fixed kind each is an integer with the Q format given beside it.
 */
#ifndef OSF_H
#define OSF_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "osf_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------
 * Quantity types
 * ------------------------------------------------------------------------------- */
#if defined(OSF_NUMERIC_DOUBLE) || defined(OSF_NUMERIC_FLOAT)
#if defined(OSF_NUMERIC_DOUBLE)
typedef double osf_real; /**< the build's real type */
#define OSF_NUMERIC_NAME "double"
#else
typedef float osf_real; /**< the build's real type */
#define OSF_NUMERIC_NAME "float"
#endif
typedef osf_real osf_speed;   /**< speed, m/s */
typedef osf_real osf_density; /**< air density, kg/m^3 */
typedef osf_real osf_angle;   /**< angle, rad */
typedef osf_real osf_ratio;   /**< dimensionless: R_m, Z, J, C_k */
typedef osf_real osf_force;   /**< force, N */
typedef osf_real osf_param;   /**< table parameter (SI) */
#else
/*
 * Fixed kind: integers only. Each quantity is a signed integer holding round(x * 2^Q)
 * (Q = fractional bits, OSF_Q_* below). Convert a sensor value x to the API with
 * round-to-nearest, e.g. v_i_mps = (osf_speed)lround(v * (1 << OSF_Q_SPEED)) on a host,
 * or a shift of the sensor's own fixed-point word on the target. Ranges and headroom of
 * every quantity and intermediate: fsw/osf_fixed.h (the range table).
 */
#define OSF_NUMERIC_NAME "fixed"
typedef int32_t osf_speed;   /**< speed, m/s, Q22 (+-512 m/s, LSB 2.4e-7 m/s) */
typedef int32_t osf_density; /**< air density, kg/m^3, Q30 (+-2, LSB 9.3e-10) */
typedef int32_t osf_angle;   /**< angle, rad, Q30 (+-2, LSB 9.3e-10) */
typedef int32_t osf_ratio;   /**< dimensionless R_m, Z, J, C_k: Q26 (+-32, LSB 1.5e-8) */
typedef int64_t osf_force;   /**< force, N, Q30 in 64 bits (+-8.6e9 N, LSB 9.3e-10 N) */
typedef int64_t osf_param;   /**< table parameter (as decoded, SI), Q40 in 64 bits (+-8.4e6) */
#define OSF_Q_SPEED 22
#define OSF_Q_DENSITY 30
#define OSF_Q_ANGLE 30
#define OSF_Q_RATIO 26
#define OSF_Q_FORCE 30
#define OSF_Q_PARAM 40
/* Kernel constants of osf_profile (private), int32. */
#define OSF_Q_K_ZC 24
#define OSF_Q_K_CK 28
#define OSF_Q_K_F 21
#endif

/* ---------------------------------------------------------------------------------
 * Status codes: one per distinct failure. OSF_OK is the only success.
 * ------------------------------------------------------------------------------- */
typedef enum {
    OSF_OK = 0,
    OSF_E_NULL,             /**< a required pointer argument is NULL */
    /* table image */
    OSF_E_IMAGE_SHORT,      /**< image shorter than the header, or than its declared length */
    OSF_E_IMAGE_MAGIC,      /**< first four bytes are not "OSFT" */
    OSF_E_IMAGE_VERSION,    /**< format version not supported by this build */
    OSF_E_IMAGE_LENGTH,     /**< declared length disagrees with the buffer or the profile count */
    OSF_E_IMAGE_CRC,        /**< CRC-32 over the image does not match */
    OSF_E_IMAGE_COUNT,      /**< profile count is 0 or above OSF_MAX_PROFILES */
    OSF_E_IMAGE_UNITS,      /**< units flag is not a known value */
    OSF_E_IMAGE_NAME,       /**< a name field is not NUL terminated or holds a non-printable byte */
    OSF_E_FIELD_NOT_FINITE, /**< a binary64 field is NaN or infinite (see osf_diag) */
    OSF_E_FIELD_RANGE,      /**< a field is outside its physical range (see osf_diag) */
    OSF_E_FIELD_DERIVED,    /**< a precomputed constant disagrees with its sources (see osf_diag) */
    OSF_E_ENVELOPE_Z,       /**< the table's input envelope can drive Z outside the computable range */
    /* prediction */
    OSF_E_TABLE_INVALID,    /**< the table was never loaded, or its load failed */
    OSF_E_V_I_NOT_FINITE,   /**< V_i is NaN or infinite */
    OSF_E_V_I_RANGE,        /**< V_i outside the table's [v_i_min, v_i_max] */
    OSF_E_RHO_NOT_FINITE,   /**< rho is NaN or infinite */
    OSF_E_RHO_RANGE,        /**< rho outside the table's [rho_min, rho_max] */
    OSF_E_GAMMA_NOT_FINITE, /**< gamma is NaN or infinite */
    OSF_E_GAMMA_RANGE,      /**< gamma outside [0, the table's gamma_max] */
    OSF_E_R_M_NOT_FINITE,   /**< osf_profile_at: R_m is NaN or infinite */
    OSF_E_R_M_RANGE,        /**< osf_profile_at: R_m outside (0, OSF_LIM_R_M_MAX] */
    OSF_E_Z_RANGE,          /**< osf_profile_at: Z outside [OSF_Z_HARD_MIN, OSF_Z_HARD_MAX] */
    OSF_E_INDEX,            /**< osf_profile_at: profile index >= profile count */
    OSF_STATUS_COUNT        /**< number of status codes (not a status) */
} osf_status;

/* ---------------------------------------------------------------------------------
 * Per-profile flags: the result is computed but lies outside the paper's validity.
 * ------------------------------------------------------------------------------- */
#define OSF_FLAG_RM_ABOVE_CUTOFF 0x01u /**< R_m above the table's cut-off (paper: 0.1) */
#define OSF_FLAG_RM_EXTRAPOLATED 0x02u /**< R_m outside [lo x lowest, hi x highest] tested R_m */
#define OSF_FLAG_Z_BELOW_FIT 0x04u     /**< Z below the fitted J(Z) range (default -0.1) */
#define OSF_FLAG_Z_ABOVE_FIT 0x08u     /**< Z at or above the fitted range end (default 0.8) */
#define OSF_FLAG_INVALID 0x80u         /**< the result is not a prediction (error status) */

/* ---------------------------------------------------------------------------------
 * Table image fields, for diagnostics: osf_diag names the one that failed.
 * ------------------------------------------------------------------------------- */
typedef enum {
    OSF_FIELD_NONE = 0,
    /* header */
    OSF_FIELD_G, OSF_FIELD_MASS, OSF_FIELD_INV_MASS, OSF_FIELD_RM_CUTOFF,
    OSF_FIELD_RM_EXT_LO, OSF_FIELD_RM_EXT_HI, OSF_FIELD_Z_FIT_MIN, OSF_FIELD_Z_FIT_MAX,
    OSF_FIELD_V_I_MIN, OSF_FIELD_V_I_MAX, OSF_FIELD_RHO_MIN, OSF_FIELD_RHO_MAX,
    OSF_FIELD_GAMMA_MAX,
    /* profile */
    OSF_FIELD_H, OSF_FIELD_D_REF, OSF_FIELD_S, OSF_FIELD_N_FILL, OSF_FIELD_I_CHUTE,
    OSF_FIELD_C_Z, OSF_FIELD_S_FB, OSF_FIELD_I_FB, OSF_FIELD_R_M_TEST, OSF_FIELD_V_I_TEST,
    OSF_FIELD_C_K_TEST, OSF_FIELD_COS_GAMMA_TEST, OSF_FIELD_SQRT_S, OSF_FIELD_S_1P5,
    OSF_FIELD_CK_PREFACTOR, OSF_FIELD_HN,
    OSF_FIELD_COUNT
} osf_field;

/** Where a table load failed. profile is -1 for the header. */
typedef struct {
    osf_field field;  /**< the field that failed, OSF_FIELD_NONE if not a field check */
    int32_t profile;  /**< profile index, -1 for header fields */
    uint32_t offset;  /**< byte offset of the failing field or check in the image */
} osf_diag;

/* ---------------------------------------------------------------------------------
 * Decoded table. Caller-owned storage; fill it only through osf_table_load.
 * Fields are readable (host tools print them); do not write them.
 * ------------------------------------------------------------------------------- */
#if defined(OSF_NUMERIC_FIXED)
/* Fixed kind: the same fields. Table parameters (osf_param) are int64 Q40, read-only
 * information for tools and logs; the flight path uses only the int32 kernel constants,
 * normalised to the table's envelope so that each one is bounded (fsw/osf_fixed.h). */
typedef struct {
    char test[OSF_NAME_LEN];   /**< drop-test id, e.g. "CDT-3-4" */
    char member[OSF_NAME_LEN]; /**< cluster member id, e.g. "SN5" */
    /* opening profile (SI), Q40 */
    osf_param h;               /**< fill-time ratio H */
    osf_param d_ref;           /**< reference diameter, m */
    osf_param s;               /**< steady drag area S, m^2 */
    osf_param n_fill;          /**< non-dimensional fill time */
    osf_param i_chute;         /**< parachute drag integral (Eq. 15) */
    osf_param c_z;             /**< Z = 0 specific air momentum rate (Eq. 13) */
    osf_param s_fb;            /**< forebody drag-area share at t_i, m^2 */
    osf_param i_fb;            /**< forebody drag integral (Eq. 11) */
    osf_param r_m_test;        /**< mass ratio of the drop test */
    osf_param v_i_test;        /**< V_i of the drop test, m/s */
    osf_param c_k_test;        /**< measured C_k of the drop test */
    osf_param cos_gamma_test;  /**< <cos gamma> of the drop test */
    /* kernel constants, derived at load (private) */
    osf_ratio k_rm1;           /**< R_m at rho = rho_ref (table): rho_ref S^1.5 / m, Q26 */
    int32_t k_zr1;             /**< C_z term of Z at rho_ref: H n_fill C_z k_rm1, Q25 */
    int32_t k_zc;              /**< Z per unit R_m: H n_fill C_z, Q24 */
    osf_ratio k_zg1;           /**< gravity term of Z at v_i_min, gamma 0:
                                    H n_fill g D_ref / v_i_min^2, Q26 */
    int32_t k_ck;              /**< Eq. 8 prefactor, Q28 */
    int32_t k_f;               /**< 0.5 S, m^2, Q21 */
} osf_profile;

typedef struct {
    uint32_t magic_ok;          /**< private: OSF_TABLE_VALID when loaded, else 0 */
    uint32_t count;             /**< number of profiles */
    uint32_t units;             /**< units of the source data: 0 = SI, 1 = US customary */
    char stage[OSF_NAME_LEN];   /**< stage name, e.g. "mains" */
    osf_param g;                /**< gravitational acceleration, m/s^2, Q40 */
    osf_param mass;             /**< mass per cluster member, kg, Q40 */
    osf_param inv_mass;         /**< 1 / mass, 1/kg, Q40 */
    osf_param rm_cutoff;        /**< R_m flag threshold (paper: 0.1), Q40 */
    osf_param rm_lo;            /**< lower R_m of the extrapolation range, Q40 */
    osf_param rm_hi;            /**< upper R_m of the extrapolation range, Q40 */
    osf_param z_fit_min;        /**< fitted J(Z) range: flag below, Q40 */
    osf_param z_fit_max;        /**< fitted J(Z) range: flag at or above, Q40 */
    osf_speed v_i_min;          /**< validated input envelope */
    osf_speed v_i_max;
    osf_density rho_min;
    osf_density rho_max;
    osf_angle gamma_max;
    uint32_t rho_shift;         /**< private: rho_ref = 2^(1 - rho_shift) kg/m^3, the power of
                                     two with rho_max < rho_ref <= 2 rho_max */
    osf_ratio fl_rm_cutoff;     /**< private: flag thresholds in Q26 (rm_hi saturated at */
    osf_ratio fl_rm_lo;         /**< INT32_MAX above 32, where every R_m, <= 10, stays below) */
    osf_ratio fl_rm_hi;
    osf_ratio fl_z_min;
    osf_ratio fl_z_max;
    osf_profile profile[OSF_MAX_PROFILES];
} osf_table;
#else
typedef struct {
    char test[OSF_NAME_LEN];   /**< drop-test id, e.g. "CDT-3-4" */
    char member[OSF_NAME_LEN]; /**< cluster member id, e.g. "SN5" */
    /* opening profile (SI) */
    osf_param h;               /**< fill-time ratio H */
    osf_param d_ref;           /**< reference diameter, m */
    osf_param s;               /**< steady drag area S, m^2 */
    osf_param n_fill;          /**< non-dimensional fill time */
    osf_param i_chute;         /**< parachute drag integral (Eq. 15) */
    osf_param c_z;             /**< Z = 0 specific air momentum rate (Eq. 13) */
    osf_param s_fb;            /**< forebody drag-area share at t_i, m^2 */
    osf_param i_fb;            /**< forebody drag integral (Eq. 11) */
    osf_param r_m_test;        /**< mass ratio of the drop test */
    osf_param v_i_test;        /**< V_i of the drop test, m/s */
    osf_param c_k_test;        /**< measured C_k of the drop test */
    osf_param cos_gamma_test;  /**< <cos gamma> of the drop test */
    /* kernel constants, derived at load (private) */
    osf_param k_rm;            /**< R_m per unit rho: S^1.5 / m, m^3/kg */
    osf_param k_zc;            /**< Z per unit R_m: H n_fill C_z */
    osf_param k_zr;            /**< Z per unit rho: k_zc k_rm, m^3/kg */
    osf_param k_zg;            /**< Z per unit cos(gamma)/V_i^2: H n_fill g D_ref, m^2/s^2 */
    osf_param k_ck;            /**< Eq. 8 prefactor (2 sqrt(S)/D_ref - S_fb I_fb/S) C_z/I_chute */
    osf_param k_f;             /**< 0.5 S, m^2 */
} osf_profile;

typedef struct {
    uint32_t magic_ok;          /**< private: OSF_TABLE_VALID when loaded, else 0 */
    uint32_t count;             /**< number of profiles */
    uint32_t units;             /**< units of the source data: 0 = SI, 1 = US customary */
    char stage[OSF_NAME_LEN];   /**< stage name, e.g. "mains" */
    osf_param g;                /**< gravitational acceleration, m/s^2 */
    osf_param mass;             /**< mass per cluster member, kg */
    osf_param inv_mass;         /**< 1 / mass, 1/kg */
    osf_param rm_cutoff;        /**< R_m flag threshold (paper: 0.1) */
    osf_param rm_lo;            /**< lower R_m of the extrapolation range (ext_lo x lowest tested) */
    osf_param rm_hi;            /**< upper R_m of the extrapolation range (ext_hi x highest tested) */
    osf_param z_fit_min;        /**< fitted J(Z) range: flag below */
    osf_param z_fit_max;        /**< fitted J(Z) range: flag at or above */
    osf_speed v_i_min;          /**< validated input envelope */
    osf_speed v_i_max;
    osf_density rho_min;
    osf_density rho_max;
    osf_angle gamma_max;
    osf_profile profile[OSF_MAX_PROFILES];
} osf_table;
#endif

/** Value of osf_table.magic_ok once a load succeeded. */
#define OSF_TABLE_VALID 0x4F534654u

/** Line-stretch measurements. */
typedef struct {
    osf_speed v_i_mps;                  /**< speed at line stretch, m/s (> 0) */
    osf_density rho_kgpm3;              /**< air density during inflation, kg/m^3 (> 0) */
    osf_angle gamma_from_vertical_rad;  /**< flight angle FROM THE LOCAL VERTICAL, rad, [0, pi/2] */
} osf_input;

/** One profile's prediction. */
typedef struct {
    osf_ratio r_m;   /**< mass ratio (Eq. 2) */
    osf_ratio z;     /**< scaling parameter (Eq. 10) */
    osf_ratio j;     /**< universal scaling function J(Z) (Eq. 9) */
    osf_ratio c_k;   /**< opening shock factor (Eq. 8) */
    osf_force f_max; /**< peak member load (Eq. 1), N */
    uint32_t flags;  /**< OSF_FLAG_* */
} osf_profile_result;

/** Envelope over all profiles of one call. */
typedef struct {
    osf_force max;      /**< largest f_max, N */
    uint32_t max_index; /**< profile giving max */
    osf_force min;      /**< smallest f_max, N */
    osf_force mean;     /**< mean f_max, N */
    uint32_t flags;     /**< union of the profiles' flags */
} osf_envelope;

typedef struct {
    uint32_t count;                                /**< profiles evaluated */
    osf_profile_result profile[OSF_MAX_PROFILES];  /**< per profile, [0, count) */
    osf_envelope envelope;
} osf_result;

/* ---------------------------------------------------------------------------------
 * Functions
 * ------------------------------------------------------------------------------- */

/**
 * @brief Decode and validate a table image ("OSFT", see README) into @p table.
 *
 * Checks, in order: length >= header, magic, version, declared length, CRC-32,
 * profile count, units flag, names, then every binary64 field
 * (finite, physical range, derived constants consistent), then that the table's
 * input envelope keeps Z inside [OSF_Z_HARD_MIN, OSF_Z_HARD_MAX] for every profile.
 * On any failure @p table is zeroed (marked invalid) and @p diag says where.
 *
 * @param[in]  image      table image bytes
 * @param[in]  image_len  bytes available at @p image
 * @param[out] table      decoded table (caller storage)
 * @param[out] diag       failure location; may be NULL
 * @return OSF_OK; OSF_E_NULL (image or table NULL); OSF_E_IMAGE_SHORT; OSF_E_IMAGE_MAGIC;
 *         OSF_E_IMAGE_VERSION; OSF_E_IMAGE_LENGTH; OSF_E_IMAGE_CRC; OSF_E_IMAGE_COUNT;
 *         OSF_E_IMAGE_UNITS; OSF_E_IMAGE_NAME; OSF_E_FIELD_NOT_FINITE;
 *         OSF_E_FIELD_RANGE; OSF_E_FIELD_DERIVED; OSF_E_ENVELOPE_Z.
 */
osf_status osf_table_load(const uint8_t *image, size_t image_len, osf_table *table,
                          osf_diag *diag);

/**
 * @brief Predict every profile's peak member load at line stretch (Eqs. 1, 2, 8-10).
 *
 * On error every output is zeroed, count is 0 and envelope.flags is OSF_FLAG_INVALID.
 *
 * @param[in]  table   a table loaded by osf_table_load
 * @param[in]  input   line-stretch measurements (SI, gamma from the vertical)
 * @param[out] result  per-profile results and envelope
 * @return OSF_OK; OSF_E_NULL; OSF_E_TABLE_INVALID; OSF_E_V_I_NOT_FINITE; OSF_E_V_I_RANGE;
 *         OSF_E_RHO_NOT_FINITE; OSF_E_RHO_RANGE; OSF_E_GAMMA_NOT_FINITE; OSF_E_GAMMA_RANGE.
 */
osf_status osf_predict(const osf_table *table, const osf_input *input, osf_result *result);

/**
 * @brief Evaluate one profile at a given mass ratio (ground use: drawing C_k-R_m curves).
 *
 * Like osf_predict for profile @p index, but R_m is @p r_m instead of rho k_rm; rho
 * still scales F_max. Z is checked at run time against the hard range.
 *
 * @param[in]  table  a loaded table
 * @param[in]  index  profile index, < table->count
 * @param[in]  input  line-stretch measurements
 * @param[in]  r_m    mass ratio, (0, OSF_LIM_R_M_MAX]
 * @param[out] out    the profile's result (zeroed, OSF_FLAG_INVALID on error)
 * @return OSF_OK; OSF_E_NULL; OSF_E_TABLE_INVALID; OSF_E_INDEX; the input errors of
 *         osf_predict; OSF_E_R_M_NOT_FINITE; OSF_E_R_M_RANGE; OSF_E_Z_RANGE.
 */
osf_status osf_profile_at(const osf_table *table, uint32_t index, const osf_input *input,
                          osf_ratio r_m, osf_profile_result *out);

/**
 * @brief cos(x) for x in [0, pi/2] from the module's bounded polynomial (no libm).
 * @param[in] x angle, rad; clamped to [0, pi/2]
 * @return cos(x)
 */
osf_ratio osf_cos(osf_angle x);

/** @brief Stable upper-case name of a status ("OSF_E_RHO_RANGE"); "?" if unknown. */
const char *osf_status_name(osf_status status);

/** @brief Field name as in the README ("c_z", "v_i_min"); "?" if unknown. */
const char *osf_field_name(osf_field field);

/* ---------------------------------------------------------------------------------
 * Table image layout constants (README "Table image" gives the byte map)
 * ------------------------------------------------------------------------------- */
#define OSF_IMAGE_MAGIC "OSFT"
#define OSF_IMAGE_VERSION 1u
#define OSF_IMAGE_HEADER_BYTES 136u
#define OSF_IMAGE_PROFILE_F64 16u
#define OSF_IMAGE_PROFILE_BYTES (2u * OSF_NAME_LEN + 8u * OSF_IMAGE_PROFILE_F64)
#define OSF_IMAGE_CRC_BYTES 4u
#define OSF_IMAGE_BYTES(n) (OSF_IMAGE_HEADER_BYTES + (n) * OSF_IMAGE_PROFILE_BYTES + OSF_IMAGE_CRC_BYTES)
#define OSF_IMAGE_MAX_BYTES OSF_IMAGE_BYTES(OSF_MAX_PROFILES)

#ifdef __cplusplus
}
#endif

#endif /* OSF_H */

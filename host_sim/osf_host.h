/*
 * osf_host.h - ground/host helpers shared by the osf tools (hosted C, double precision).
 *   - the ground equations (Eqs. 2, 8-10, 13) in double, independent of the flight build
 *   - the table image encoder (README "Table image")
 *   - a small CSV reader that reports file:line:column
 *   - atomic file output (temporary name, then rename)
 */
#ifndef OSF_HOST_H
#define OSF_HOST_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "osf.h"

/* ---- Units ---- */
#define OSFH_G_SI 9.80665                 /* m/s^2 */
#define OSFH_G_US 32.174049               /* ft/s^2 */
#define OSFH_FT 0.3048                    /* m per ft */
#define OSFH_SLUG 14.593902937206364      /* kg per slug */
#define OSFH_LBF 4.4482216152605          /* N per lbf */
#define OSFH_SLUGFT3 515.3788183931961    /* kg/m^3 per slug/ft^3 */

/* ---- Ground equations (double) ---- */
/** Eq. 9 with the paper's Z < 0 rule. */
double osfh_j(double z);
/** Eq. 10: Z = H n_fill (C_z R_m - g D_ref cos(gamma) / V_i^2). */
double osfh_z(double hn, double c_z, double r_m, double g, double d_ref, double v_i,
              double cos_gamma);
/** Eq. 8 prefactor without C_z: (2 sqrt(S)/D_ref - S_fb I_fb / S) / I_chute (Eq. 13's P). */
double osfh_p(double s, double d_ref, double s_fb, double i_fb, double i_chute);

/** One drop-test data point (one member of one drop), consistent units. */
typedef struct {
    char test[OSF_NAME_LEN];
    char member[OSF_NAME_LEN];
    int line; /* CSV line, for messages */
    double h, d_ref, v_i, r_m, n_fill, s, c_k, i_chute, s_fb, i_fb, cos_gamma;
} osfh_drop;

/** Eq. 13 reconstruction result. */
typedef struct {
    int ok;           /* 0: negative discriminant, no profile */
    double c_z;       /* smaller ("negative") root */
    double z;         /* Eq. 10 at the test's R_m, V_i */
    double c_k_model; /* Eqs. 8-10 with the full J at the test point */
    double deviation; /* c_k_model / c_k - 1 */
    double disc;      /* discriminant */
} osfh_recon;

/** Eq. 13: smaller root of (P b R_m) C_z^2 - P (1 + b G) C_z + C_k = 0. */
osfh_recon osfh_reconstruct(const osfh_drop *d, double g);

/* ---- Table image encoder ---- */
typedef struct {
    char test[OSF_NAME_LEN];
    char member[OSF_NAME_LEN];
    double h, d_ref, s, n_fill, i_chute, c_z, s_fb, i_fb, r_m_test, v_i_test, c_k_test,
        cos_gamma_test; /* SI */
} osfh_profile;

typedef struct {
    char stage[OSF_NAME_LEN];
    unsigned units; /* units of the source data: 0 SI, 1 US */
    double g, mass, rm_cutoff, rm_ext_lo, rm_ext_hi, z_fit_min, z_fit_max;
    double v_i_min, v_i_max, rho_min, rho_max, gamma_max; /* SI */
    unsigned count;
    osfh_profile p[OSF_MAX_PROFILES];
} osfh_table;

/** Defaults: paper's validity limits, absolute input envelope of osf_config.h. */
void osfh_table_defaults(osfh_table *t);

/** Encode @p t (derived constants computed here). Returns bytes written, 0 if cap too small. */
size_t osfh_image_encode(const osfh_table *t, uint8_t *buf, size_t cap);

/** Write the image as C source: `const uint8_t <sym>[]` and `const size_t <sym>_len`. */
int osfh_write_c_source(FILE *f, const char *sym, const uint8_t *img, size_t len);

/* ---- Files ---- */
/** Read a whole file (max bytes); returns malloc'd buffer or NULL with errno-ish message. */
uint8_t *osfh_read_file(const char *path, size_t max, size_t *len, char *err, size_t errlen);

/**
 * Atomic output: write to "<path>.tmp.<pid>", fsync, rename over @p path.
 * On any failure the temporary is removed and @p path is untouched.
 */
typedef struct {
    FILE *f;
    char tmp[4096];
    char path[4096];
} osfh_out;
int osfh_out_open(osfh_out *o, const char *path, char *err, size_t errlen);
int osfh_out_commit(osfh_out *o, char *err, size_t errlen);
void osfh_out_abort(osfh_out *o);

/* ---- CSV ---- */
#define OSFH_CSV_MAX_COLS 64
#define OSFH_CSV_MAX_LINE 4096
typedef struct {
    const char *name; /* file name for messages */
    FILE *f;
    int line;                     /* current line number (1-based) */
    int ncols;                    /* cells in the current record */
    char buf[OSFH_CSV_MAX_LINE];  /* current line, cells NUL-split in place */
    char *cell[OSFH_CSV_MAX_COLS];
    int col[OSFH_CSV_MAX_COLS];   /* 1-based column (character) where each cell starts */
} osfh_csv;

/** Open; returns 0 or -1 with message. */
int osfh_csv_open(osfh_csv *c, const char *path, char *err, size_t errlen);
/** Next non-empty record: 1 got one, 0 EOF, -1 error (message names file:line). */
int osfh_csv_next(osfh_csv *c, char *err, size_t errlen);
void osfh_csv_close(osfh_csv *c);
/** Index of header cell @p name in the current record, or -1. */
int osfh_csv_find(const osfh_csv *c, const char *name);
/** Strict number: whole cell must parse, finite. Returns 0 ok, -1 not a number. */
int osfh_parse_double(const char *s, double *out);

#endif /* OSF_HOST_H */

/*
 * ground.h - ground-analysis helpers shared by osf-trace, osf-sim, osf-mc and osf-curves
 * (hosted C99, double precision). Prefix osfg_.
 *
 *   - drop time histories ("traces"): reading, in-memory form, analysis into one
 *     osf-tablegen summary row per cluster member (Eqs. 2, 3, 11, 14, 15)
 *   - the planar descent simulator behind osf-sim (inflation model documented below)
 *   - a seedable random generator and percentiles for osf-mc
 *
 * Units: every routine works in one consistent unit system (SI or US customary); the
 * simulator works in SI and converts only when writing.
 */
#ifndef OSF_GROUND_H
#define OSF_GROUND_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "osf.h"

#define OSFG_MAX_MEMBERS 8 /* cluster members per trace / simulated drop */
#define OSFG_ERR_LEN 512

/* ------------------------------------------------------------------ units */
typedef enum { OSFG_SI = 0, OSFG_US = 1 } osfg_units;
/** "si" / "us" -> units; -1 if neither. */
int osfg_units_parse(const char *s);

/* ------------------------------------------------------------------ traces */
/**
 * Member metadata (one row of the meta CSV: test,member,d_0,reefing_ratio,h,total_mass
 * and optionally scd_steady). d_0 in m or ft, total_mass in kg or slug (whole cluster
 * payload plus parachutes, Eq. 3's M_total), scd_steady 0 = measure it from the trace.
 */
typedef struct {
    char test[OSF_NAME_LEN];
    char member[OSF_NAME_LEN];
    double d_0, reefing_ratio, h, total_mass, scd_steady;
    int line; /* line in the meta file, for messages */
} osfg_meta;

/**
 * A drop's time history. Column names in the CSV: t, q or v (dynamic pressure or speed),
 * rho, gamma (rad from the vertical), f_fb (forebody drag, whole payload, >= 0), and
 * f_<member> for every member (riser load). All arrays have n samples.
 */
typedef struct {
    size_t n, cap;
    size_t nmem;
    char member[OSFG_MAX_MEMBERS][OSF_NAME_LEN];
    int have_q;        /* 1: q holds measured dynamic pressure; 0: q = 0.5 rho v^2 */
    double *t, *q, *v, *rho, *gamma, *f_fb;
    double *f[OSFG_MAX_MEMBERS];
    int *line;         /* CSV line of each sample (0 for in-memory traces) */
} osfg_trace;

void osfg_trace_init(osfg_trace *tr, size_t nmem);
/** Append one sample (grows arrays). f has nmem entries. Returns 0, -1 out of memory. */
int osfg_trace_push(osfg_trace *tr, double t, double q, double v, double rho, double gamma,
                    double f_fb, const double *f, int line);
void osfg_trace_free(osfg_trace *tr);

/** Read the meta CSV. *meta is malloc'd. Returns 0 or -1 with err. */
int osfg_meta_read(const char *path, osfg_meta **meta, size_t *n, char *err);

/** Read a trace CSV for the members of meta (columns f_<member>). Returns 0 or -1. */
int osfg_trace_read(const char *path, const osfg_meta *meta, size_t nmeta, osfg_trace *tr,
                    char *err);

/** Write a trace CSV (header then one line per sample); q or v by write_q. */
int osfg_trace_write(FILE *f, const osfg_trace *tr, int write_q);

/** Detection thresholds of the analysis (defaults from osfg_analysis_defaults). */
typedef struct {
    double snatch_min_frac; /* a snatch peak is >= this fraction of the trace's peak (0.05) */
    double snatch_drop;     /* ...and the load then drops by >= this fraction of it (0.10) */
    double peak_rise;       /* peak drag >= (1 + this) x the trough after the snatch (0.5) */
    size_t min_samples;     /* whole trace (20) */
    size_t min_tail;        /* samples after peak drag, for the steady drag area (10) */
    double tail_frac;       /* steady drag area: mean F/q over this last fraction after peak (0.5) */
    size_t smooth;          /* centred moving-average width applied before detection (1 = off) */
} osfg_analysis_opts;

void osfg_analysis_defaults(osfg_analysis_opts *o);

/** One member's summary (units of the trace). */
typedef struct {
    char test[OSF_NAME_LEN];
    char member[OSF_NAME_LEN];
    size_t i_snatch, i_i, i_f;      /* sample indices: snatch peak, t_i, t_f */
    double t_snatch, f_snatch;
    double t_i, t_f, f_max;
    double v_i, q_i, rho_i;         /* at t_i */
    double rho;                     /* drop's inflation density (used for R_m) */
    double h, d_ref, s, mass, r_m;  /* Eqs. 2-3 */
    double n_fill, c_k;
    double i_eq14, i_eq15;          /* Eq. 14 raw, Eq. 15 corrected (goes to the table) */
    double s_fb, i_fb;              /* forebody share at t_i, Eq. 11 (0, 0 if no forebody drag) */
    double cos_gamma;               /* <cos gamma> over [t_i, t_f] */
} osfg_summary;

/**
 * Analyse a trace: per member (in meta order) snatch peak, t_i (the load minimum right
 * after the first snatch peak), t_f (peak drag after t_i) and the summary quantities.
 * src names the trace for messages. Returns 0 or -1 with a message naming the member,
 * its column and what was expected.
 */
int osfg_trace_analyze(const osfg_trace *tr, const osfg_meta *meta, size_t nmeta,
                       const osfg_analysis_opts *o, const char *src, osfg_summary *out,
                       char *err);

/** The osf-tablegen input header. */
extern const char osfg_summary_header[];
/** Write summary rows in the osf-tablegen input format (header included). */
void osfg_summary_write(FILE *f, const osfg_summary *s, size_t n);
/** Write the detailed report (t_i, t_f, both drag integrals, ...). */
void osfg_report_write(FILE *f, const osfg_summary *s, size_t n);

/* ------------------------------------------------------------------ simulator */
/**
 * Planar descent of a payload under an inflating cluster (SI).
 *
 * Bodies: the payload (point mass, 2 translational DOF in the vertical plane, forebody
 * drag 0.5 rho V^2 (S C_D)_fb along -V) and one canopy per member (point mass m_c,
 * 2 DOF) tied to the payload by an elastic riser + suspension line of length L
 * (tension k e + c de/dt when stretched, 0 when slack; k, c from a snatch period and a
 * damping ratio). Gravity g on every body; density from the 1976 U.S. Standard
 * Atmosphere at the payload's altitude; RK4 at a fixed step.
 *
 * Line stretch is t = 0: each canopy is L behind the payload along the velocity and
 * slower by dv_ls, so the line snatches. Inflation model: until inflation starts the
 * canopy has the drag area s0_frac S. Inflation starts at the first riser-load minimum
 * after the first snatch peak (t_i). From then the drag area grows with the distance x
 * the canopy has travelled through the air:
 *     S C_D(x) = S [ s0 + (1 - s0) xi^p ],   xi = min(1, x / (fill_dist D_ref)),
 * reaching the reefed-stage steady S after fill_dist reference diameters; optionally an
 * over-inflation bump S (1 + overshoot sin(pi (xi - 1) / overshoot_len)) for
 * 1 < xi < 1 + overshoot_len, then S. Without the bump, at constant
 * speed and without inertia this gives n_fill = fill_dist, C_k = 1 and
 * I = s0 + (1 - s0) / (p + 1) (Eqs. 14 and 15 alike): the analytic round-trip case.
 */
typedef struct {
    char name[OSF_NAME_LEN];
    double d_0;            /* nominal diameter, m */
    double reefing_ratio;  /* D_ref = sqrt(ratio) D_0 */
    double h;              /* canopy fill-time ratio H (metadata only) */
    double s;              /* steady drag area of the reefed stage, m^2 */
    double s0_frac;        /* drag area before inflation / S */
    double fill_dist;      /* fill distance in reference diameters */
    double fill_exp;       /* growth exponent p */
    double m_c;            /* canopy mass, kg */
    double dv_ls;          /* canopy speed deficit at line stretch, m/s */
    double line_len;       /* L, m */
    double snatch_period;  /* 2 pi sqrt(m_c / k), s */
    double snatch_zeta;    /* damping ratio of the line */
    double overshoot;      /* over-inflation: peak drag area (1 + overshoot) S ... */
    double overshoot_len;  /* ... over this many fill distances after xi = 1 (0: none) */
} osfg_sim_member;

typedef struct {
    char test[OSF_NAME_LEN];
    size_t nmem;
    osfg_sim_member mem[OSFG_MAX_MEMBERS];
    double total_mass;  /* payload + canopies, kg */
    double s_fb;        /* forebody drag area of the whole payload, m^2 */
    double alt0;        /* altitude at line stretch, m */
    double v0;          /* speed at line stretch, m/s */
    double gamma0;      /* flight angle from the vertical at line stretch, rad */
    double g;           /* m/s^2 */
    double rho_scale;   /* density = rho_scale x standard density (1 = standard day) */
    double dt;          /* integration step, s */
    double dt_out;      /* trace sample spacing, s (multiple of dt) */
    double t_max;       /* give up after, s */
    int fill_time;      /* 0: drag area grows with distance through the air (default);
                           1: with V_i (t - t_i), i.e. a fixed fill time n_fill D_ref / V_i
                           whatever the deceleration (the paper's assumption) */
} osfg_sim_cfg;

/** The simulator's own record per member (exact event times of its integration). */
typedef struct {
    double t_i, t_f, t_full;        /* inflation start, peak riser load, full open */
    double v_i, q_i, rho_i;         /* payload at t_i */
    double f_max, f_snatch;
    double n_fill;                  /* (t_f - t_i) v_i / D_ref */
    double c_k;                     /* f_max / (q_i S) */
    double i_eq14;                  /* integral of the riser load */
    double i_eq15;                  /* q_i x integral of the model's drag area */
    double s_fb_share;              /* forebody drag area share at t_i, m^2 */
} osfg_sim_truth;

typedef struct {
    double v_ls, rho_ls, gamma_ls;  /* at line stretch (what the flight module sees) */
    double t_end;
    osfg_sim_truth m[OSFG_MAX_MEMBERS];
} osfg_sim_result;

/** Presets "mains" (3 CPAS-like ringsail mains) and "drogues" (2 conical ribbons). */
int osfg_sim_preset(osfg_sim_cfg *c, const char *stage);
/** Run; fills res and, if tr != NULL, the trace (SI). Returns 0 or -1 with err. */
int osfg_sim_run(const osfg_sim_cfg *c, osfg_sim_result *res, osfg_trace *tr, char *err);
/** Write the meta CSV matching a simulated drop, in the given units. */
void osfg_sim_write_meta(FILE *f, const osfg_sim_cfg *c, osfg_units u);
/** Convert an SI trace in place to US customary units. */
void osfg_trace_to_us(osfg_trace *tr);

/* ------------------------------------------------------------------ random, statistics */
typedef struct {
    uint64_t s[4];
} osfg_rng;
void osfg_rng_seed(osfg_rng *r, uint64_t seed); /* splitmix64 expansion */
uint64_t osfg_rng_u64(osfg_rng *r);              /* xoshiro256** */
double osfg_rng_uniform(osfg_rng *r);            /* [0, 1) */
double osfg_rng_normal(osfg_rng *r);             /* N(0, 1), polar Box-Muller */

/** Percentile p (0-100) of sorted x[0..n), linear interpolation between ranks. */
double osfg_percentile_sorted(const double *x, size_t n, double p);
/** Sort doubles ascending. */
void osfg_sort(double *x, size_t n);

/* ------------------------------------------------------------------ Monte Carlo */
/**
 * Dispersions of one Monte Carlo run (SI). Per sample: V_i ~ N(v_mean, v_sd);
 * altitude ~ N(alt_mean, alt_sd) -> 1976 density x (1 + N(0, rho_sd_frac)) (day-to-day
 * deviation from the standard); gamma ~ |N(0, gamma_sd)| (from the vertical); mass per
 * member ~ table mass x (1 + N(0, mass_sd_frac)); each member draws its opening profile
 * uniformly from the table (drop-to-drop scatter of n_fill, I, C_z, S_fb). V_i, rho and
 * gamma are clipped into the table's validated envelope (counted); a sample whose Z falls
 * outside the computable range is rejected (counted).
 */
typedef struct {
    size_t samples, members, bins;
    uint64_t seed;
    double v_mean, v_sd, alt_mean, alt_sd, rho_sd_frac, gamma_sd, mass_sd_frac;
} osfg_mc_cfg;

#define OSFG_MC_NPCT 4
extern const double osfg_mc_pct[OSFG_MC_NPCT]; /* 50, 90, 99, 99.87 */

typedef struct {
    size_t members, accepted, rejected, clipped, bins;
    /* rows 0..members-1: members; row members: cluster maximum */
    double pct[OSFG_MAX_MEMBERS + 1][OSFG_MC_NPCT];
    double mean[OSFG_MAX_MEMBERS + 1], min[OSFG_MAX_MEMBERS + 1], max[OSFG_MAX_MEMBERS + 1];
    double h_lo, h_width;
    size_t *hist;                       /* (members + 1) x bins counts */
    size_t profile_draws[OSF_MAX_PROFILES];
    double seconds_sampling, seconds_total;
} osfg_mc_result;

/** Run; r->hist is malloc'd (osfg_mc_free). Returns 0 or -1 with err. */
int osfg_mc_run(const osf_table *t, const osfg_mc_cfg *c, osfg_mc_result *r, char *err);
void osfg_mc_free(osfg_mc_result *r);

/* ------------------------------------------------------------------ flight table */
/**
 * Build and load a table in process from SI summaries (what osf-tablegen does from the
 * CSV, without the reliability filter): Eq. 13 per member via the host library, image
 * encoded and loaded by the flight module. Envelope: V_i [v_lo, v_hi], rho [r_lo, r_hi],
 * gamma [0, pi/2]. Returns 0 or -1 with err (no root, or the load's status).
 */
int osfg_table_from_summary(const osfg_summary *s, size_t n, double mass_per_member,
                            double v_lo, double v_hi, double r_lo, double r_hi, osf_table *t,
                            char *err);

/** One member of one closed-loop run: the flight module at the sim's line stretch. */
typedef struct {
    int profile;              /* table profile of the member (same member name) */
    osf_status status;        /* osf_profile_at's */
    double r_m, r_m_test;     /* Eq. 2 with the run's mass per member and the table's S */
    double z, c_k_pred, f_pred;
    uint32_t flags;
    double c_k_sim, f_sim;    /* the simulator's peak riser load and its C_k */
    double error;             /* f_pred / f_sim - 1 */
} osfg_cl_point;

/**
 * Simulate the drop of c and predict every member's peak with the flight module at
 * line stretch (V, rho, gamma of the sim; R_m = rho S^1.5 / (M_total / N) with the
 * table's S, through osf_profile_at so that a mass other than the table's can be
 * flown). pts has c->nmem entries. Returns 0, or -1 (sim failure, member without
 * profile) with err; a flight-module refusal is reported per point in status.
 */
int osfg_closed_loop(const osf_table *t, const osfg_sim_cfg *c, osfg_sim_result *res,
                     osfg_cl_point *pts, char *err);

/** Read and load a table image file; on failure err names the status (and field). */
int osfg_table_read(const char *path, osf_table *t, char *err);

#endif /* OSF_GROUND_H */

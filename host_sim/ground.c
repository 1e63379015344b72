/*
 * ground.c - trace analysis, descent simulator, random numbers (see ground.h).
 */
#include "ground.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "atmos.h"
#include "osf_host.h"
#include "osf_kind.h"

#include <time.h>

static void errf(char *err, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, OSFG_ERR_LEN, fmt, ap);
    va_end(ap);
}

int osfg_units_parse(const char *s)
{
    if (s != NULL && strcmp(s, "si") == 0) {
        return OSFG_SI;
    }
    if (s != NULL && strcmp(s, "us") == 0) {
        return OSFG_US;
    }
    return -1;
}

/* ================================================================== trace storage */

void osfg_trace_init(osfg_trace *tr, size_t nmem)
{
    memset(tr, 0, sizeof(*tr));
    tr->nmem = nmem;
}

static int grow(double **p, size_t cap)
{
    double *n = realloc(*p, cap * sizeof(double));
    if (n == NULL) {
        return -1;
    }
    *p = n;
    return 0;
}

int osfg_trace_push(osfg_trace *tr, double t, double q, double v, double rho, double gamma,
                    double f_fb, const double *f, int line)
{
    size_t j;
    if (tr->n == tr->cap) {
        size_t cap = tr->cap ? 2 * tr->cap : 1024;
        int *nl;
        if (grow(&tr->t, cap) || grow(&tr->q, cap) || grow(&tr->v, cap) ||
            grow(&tr->rho, cap) || grow(&tr->gamma, cap) || grow(&tr->f_fb, cap)) {
            return -1;
        }
        for (j = 0; j < tr->nmem; j++) {
            if (grow(&tr->f[j], cap)) {
                return -1;
            }
        }
        nl = realloc(tr->line, cap * sizeof(int));
        if (nl == NULL) {
            return -1;
        }
        tr->line = nl;
        tr->cap = cap;
    }
    tr->t[tr->n] = t;
    tr->q[tr->n] = q;
    tr->v[tr->n] = v;
    tr->rho[tr->n] = rho;
    tr->gamma[tr->n] = gamma;
    tr->f_fb[tr->n] = f_fb;
    for (j = 0; j < tr->nmem; j++) {
        tr->f[j][tr->n] = f[j];
    }
    tr->line[tr->n] = line;
    tr->n++;
    return 0;
}

void osfg_trace_free(osfg_trace *tr)
{
    size_t j;
    free(tr->t);
    free(tr->q);
    free(tr->v);
    free(tr->rho);
    free(tr->gamma);
    free(tr->f_fb);
    for (j = 0; j < OSFG_MAX_MEMBERS; j++) {
        free(tr->f[j]);
    }
    free(tr->line);
    memset(tr, 0, sizeof(*tr));
}

/* ================================================================== CSV input */

static int copy_name(char *dst, const char *src, const char *file, int line, int col,
                     const char *what, char *err)
{
    size_t n = strlen(src);
    size_t i;
    if (n == 0 || n >= OSF_NAME_LEN) {
        errf(err, "%s:%d:%d: %s: expected 1 to %d characters, got '%s'", file, line, col, what,
             OSF_NAME_LEN - 1, src);
        return -1;
    }
    for (i = 0; i < n; i++) {
        if (src[i] < 0x21 || src[i] > 0x7e) {
            errf(err, "%s:%d:%d: %s: non-printable or blank character in '%s'", file, line,
                 col, what, src);
            return -1;
        }
    }
    memcpy(dst, src, n + 1);
    return 0;
}

/* Parse cell idx of the current record as a finite number > lo (or >= lo if incl). */
static int cell_num(const osfh_csv *c, int idx, const char *name, double lo, int incl,
                    double *out, char *err)
{
    const char *s;
    if (idx >= c->ncols) {
        errf(err, "%s:%d: column '%s' missing: the record has %d cells, the header more",
             c->name, c->line, name, c->ncols);
        return -1;
    }
    s = c->cell[idx];
    if (*s == '\0') {
        errf(err, "%s:%d:%d: column '%s' is empty: expected a number", c->name, c->line,
             c->col[idx], name);
        return -1;
    }
    if (osfh_parse_double(s, out) != 0) {
        errf(err, "%s:%d:%d: column '%s': expected a finite number, got '%s'", c->name,
             c->line, c->col[idx], name, s);
        return -1;
    }
    if (incl ? !(*out >= lo) : !(*out > lo)) {
        errf(err, "%s:%d:%d: column '%s': %s must be %s %g", c->name, c->line, c->col[idx],
             name, s, incl ? ">=" : ">", lo);
        return -1;
    }
    return 0;
}

int osfg_meta_read(const char *path, osfg_meta **meta, size_t *n, char *err)
{
    static const char *const need[] = {"test", "member", "d_0", "reefing_ratio", "h",
                                       "total_mass"};
    int idx[6], i_scd, k, r;
    osfh_csv c;
    osfg_meta *m = NULL;
    size_t cnt = 0;
    *meta = NULL;
    *n = 0;
    if (osfh_csv_open(&c, path, err, OSFG_ERR_LEN) != 0) {
        return -1;
    }
    r = osfh_csv_next(&c, err, OSFG_ERR_LEN);
    if (r <= 0) {
        if (r == 0) {
            errf(err, "%s: empty: expected the header test,member,d_0,reefing_ratio,h,"
                      "total_mass[,scd_steady]", path);
        }
        osfh_csv_close(&c);
        return -1;
    }
    for (k = 0; k < 6; k++) {
        idx[k] = osfh_csv_find(&c, need[k]);
        if (idx[k] < 0) {
            errf(err, "%s:%d: missing column '%s' (header needs test,member,d_0,"
                      "reefing_ratio,h,total_mass; scd_steady optional)",
                 path, c.line, need[k]);
            osfh_csv_close(&c);
            return -1;
        }
    }
    i_scd = osfh_csv_find(&c, "scd_steady");
    m = calloc(OSFG_MAX_MEMBERS, sizeof(*m));
    if (m == NULL) {
        errf(err, "%s: out of memory", path);
        osfh_csv_close(&c);
        return -1;
    }
    while ((r = osfh_csv_next(&c, err, OSFG_ERR_LEN)) == 1) {
        osfg_meta *e = &m[cnt];
        size_t j;
        if (cnt == OSFG_MAX_MEMBERS) {
            errf(err, "%s:%d: more than %d members", path, c.line, OSFG_MAX_MEMBERS);
            r = -1;
            break;
        }
        memset(e, 0, sizeof(*e));
        e->line = c.line;
        if (idx[0] >= c.ncols || idx[1] >= c.ncols) {
            errf(err, "%s:%d: record has %d cells, expected at least %d", path, c.line,
                 c.ncols, (idx[0] > idx[1] ? idx[0] : idx[1]) + 1);
            r = -1;
            break;
        }
        if (copy_name(e->test, c.cell[idx[0]], path, c.line, c.col[idx[0]], "test", err) ||
            copy_name(e->member, c.cell[idx[1]], path, c.line, c.col[idx[1]], "member", err) ||
            cell_num(&c, idx[2], "d_0", 0.0, 0, &e->d_0, err) ||
            cell_num(&c, idx[3], "reefing_ratio", 0.0, 0, &e->reefing_ratio, err) ||
            cell_num(&c, idx[4], "h", 0.0, 0, &e->h, err) ||
            cell_num(&c, idx[5], "total_mass", 0.0, 0, &e->total_mass, err)) {
            r = -1;
            break;
        }
        if (e->reefing_ratio > 1.0) {
            errf(err, "%s:%d:%d: column 'reefing_ratio': %g must be <= 1", path, c.line,
                 c.col[idx[3]], e->reefing_ratio);
            r = -1;
            break;
        }
        if (i_scd >= 0 && i_scd < c.ncols && c.cell[i_scd][0] != '\0' &&
            cell_num(&c, i_scd, "scd_steady", 0.0, 0, &e->scd_steady, err)) {
            r = -1;
            break;
        }
        for (j = 0; j < cnt; j++) {
            if (strcmp(m[j].member, e->member) == 0) {
                errf(err, "%s:%d:%d: member '%s' repeats line %d", path, c.line,
                     c.col[idx[1]], e->member, m[j].line);
                r = -1;
                break;
            }
            if (strcmp(m[j].test, e->test) != 0 || m[j].total_mass != e->total_mass) {
                errf(err, "%s:%d: test and total_mass must be the same on every row of one "
                          "drop (line %d has %s, %g; this line %s, %g)",
                     path, c.line, m[j].line, m[j].test, m[j].total_mass, e->test,
                     e->total_mass);
                r = -1;
                break;
            }
        }
        if (r == -1) {
            break;
        }
        cnt++;
    }
    osfh_csv_close(&c);
    if (r == -1) {
        free(m);
        return -1;
    }
    if (cnt == 0) {
        errf(err, "%s: no member rows after the header", path);
        free(m);
        return -1;
    }
    *meta = m;
    *n = cnt;
    return 0;
}

enum { TC_T, TC_Q, TC_V, TC_RHO, TC_GAMMA, TC_FB, TC_COUNT };

int osfg_trace_read(const char *path, const osfg_meta *meta, size_t nmeta, osfg_trace *tr,
                    char *err)
{
    static const char *const name[TC_COUNT] = {"t", "q", "v", "rho", "gamma", "f_fb"};
    int idx[TC_COUNT], fidx[OSFG_MAX_MEMBERS];
    char fname[OSFG_MAX_MEMBERS][OSF_NAME_LEN + 2];
    osfh_csv c;
    int r, k;
    size_t j;
    osfg_trace_init(tr, nmeta);
    if (nmeta == 0 || nmeta > OSFG_MAX_MEMBERS) {
        errf(err, "%s: %zu members, expected 1 to %d", path, nmeta, OSFG_MAX_MEMBERS);
        return -1;
    }
    if (osfh_csv_open(&c, path, err, OSFG_ERR_LEN) != 0) {
        return -1;
    }
    r = osfh_csv_next(&c, err, OSFG_ERR_LEN);
    if (r <= 0) {
        if (r == 0) {
            errf(err, "%s: empty: expected a header t,q|v,rho,gamma,f_fb,f_<member>...", path);
        }
        osfh_csv_close(&c);
        return -1;
    }
    for (k = 0; k < TC_COUNT; k++) {
        idx[k] = osfh_csv_find(&c, name[k]);
    }
    tr->have_q = idx[TC_Q] >= 0;
    for (k = 0; k < TC_COUNT; k++) {
        if (idx[k] >= 0 || k == TC_Q || k == TC_V) {
            continue;
        }
        errf(err, "%s:%d: missing column '%s' (a trace needs t, q or v, rho, gamma, f_fb and "
                  "f_<member> for every member)", path, c.line, name[k]);
        osfh_csv_close(&c);
        return -1;
    }
    if (idx[TC_Q] < 0 && idx[TC_V] < 0) {
        errf(err, "%s:%d: missing column 'q' or 'v': need the dynamic pressure or the speed",
             path, c.line);
        osfh_csv_close(&c);
        return -1;
    }
    for (j = 0; j < nmeta; j++) {
        snprintf(fname[j], sizeof(fname[j]), "f_%s", meta[j].member);
        fidx[j] = osfh_csv_find(&c, fname[j]);
        if (fidx[j] < 0) {
            errf(err, "%s:%d: missing column '%s' for member %s (meta line %d)", path, c.line,
                 fname[j], meta[j].member, meta[j].line);
            osfh_csv_close(&c);
            return -1;
        }
        memcpy(tr->member[j], meta[j].member, OSF_NAME_LEN);
    }
    while ((r = osfh_csv_next(&c, err, OSFG_ERR_LEN)) == 1) {
        double t, q = 0.0, v = 0.0, rho, gam, fb, f[OSFG_MAX_MEMBERS];
        if (cell_num(&c, idx[TC_T], "t", -HUGE_VAL, 0, &t, err) ||
            cell_num(&c, idx[TC_RHO], "rho", 0.0, 0, &rho, err) ||
            cell_num(&c, idx[TC_GAMMA], "gamma", -HUGE_VAL, 0, &gam, err) ||
            cell_num(&c, idx[TC_FB], "f_fb", 0.0, 1, &fb, err)) {
            r = -1;
            break;
        }
        if (tr->have_q) {
            if (cell_num(&c, idx[TC_Q], "q", 0.0, 0, &q, err)) {
                r = -1;
                break;
            }
            v = sqrt(2.0 * q / rho);
        } else {
            if (cell_num(&c, idx[TC_V], "v", 0.0, 0, &v, err)) {
                r = -1;
                break;
            }
            q = 0.5 * rho * v * v;
        }
        if (gam < 0.0 || gam > 3.14159265358979323846) {
            errf(err, "%s:%d:%d: column 'gamma': %g rad outside [0, pi] (angle from the "
                      "vertical)", path, c.line, c.col[idx[TC_GAMMA]], gam);
            r = -1;
            break;
        }
        if (tr->n > 0 && !(t > tr->t[tr->n - 1])) {
            errf(err, "%s:%d:%d: column 't': time %.9g is not after the previous sample's "
                      "%.9g (line %d): time must increase strictly",
                 path, c.line, c.col[idx[TC_T]], t, tr->t[tr->n - 1], tr->line[tr->n - 1]);
            r = -1;
            break;
        }
        for (j = 0; j < nmeta; j++) {
            if (cell_num(&c, fidx[j], fname[j], -HUGE_VAL, 0, &f[j], err)) {
                r = -1;
                break;
            }
        }
        if (r == -1) {
            break;
        }
        if (osfg_trace_push(tr, t, q, v, rho, gam, fb, f, c.line) != 0) {
            errf(err, "%s:%d: out of memory", path, c.line);
            r = -1;
            break;
        }
    }
    osfh_csv_close(&c);
    if (r == -1) {
        osfg_trace_free(tr);
        return -1;
    }
    return 0;
}

int osfg_trace_write(FILE *f, const osfg_trace *tr, int write_q)
{
    size_t i, j;
    fprintf(f, "t,%s,rho,gamma,f_fb", write_q ? "q" : "v");
    for (j = 0; j < tr->nmem; j++) {
        fprintf(f, ",f_%s", tr->member[j]);
    }
    fputc('\n', f);
    for (i = 0; i < tr->n; i++) {
        fprintf(f, "%.6f,%.9g,%.9g,%.9g,%.9g", tr->t[i], write_q ? tr->q[i] : tr->v[i],
                tr->rho[i], tr->gamma[i], tr->f_fb[i]);
        for (j = 0; j < tr->nmem; j++) {
            fprintf(f, ",%.9g", tr->f[j][i]);
        }
        fputc('\n', f);
    }
    return ferror(f) ? -1 : 0;
}

/* ================================================================== analysis */

void osfg_analysis_defaults(osfg_analysis_opts *o)
{
    o->snatch_min_frac = 0.05;
    o->snatch_drop = 0.10;
    o->peak_rise = 0.5;
    o->min_samples = 20;
    o->min_tail = 10;
    o->tail_frac = 0.5;
    o->smooth = 1;
}

/* Trapezoid integral of y over t on [a, b] (sample indices). */
static double trapz(const double *t, const double *y, size_t a, size_t b)
{
    double s = 0.0;
    size_t i;
    for (i = a; i < b; i++) {
        s += 0.5 * (y[i] + y[i + 1]) * (t[i + 1] - t[i]);
    }
    return s;
}

/* Centred moving average of width w (odd; shrinks at the ends). */
static void smooth(const double *x, double *y, size_t n, size_t w)
{
    size_t i, h = w / 2;
    for (i = 0; i < n; i++) {
        size_t a = i >= h ? i - h : 0, b = i + h < n ? i + h : n - 1, k;
        double s = 0.0;
        for (k = a; k <= b; k++) {
            s += x[k];
        }
        y[i] = s / (double)(b - a + 1);
    }
}

static const char *where(const char *src)
{
    return src != NULL ? src : "trace";
}

/* Snatch, t_i, t_f of one member's load f (smoothed copy). */
static int detect(const osfg_trace *tr, const double *f, const osfg_analysis_opts *o,
                  const char *src, const char *member, size_t *snatch, size_t *ti, size_t *tf,
                  char *err)
{
    size_t n = tr->n, i, m = 0, k;
    double fpk = -HUGE_VAL;
    int found = 0;
    for (i = 0; i < n; i++) {
        fpk = f[i] > fpk ? f[i] : fpk;
    }
    if (!(fpk > 0.0)) {
        errf(err, "%s: member %s (column f_%s): the load is never positive: no snatch or peak",
             where(src), member, member);
        return -1;
    }
    for (i = 1; i + 1 < n && !found; i++) {
        if (!(f[i] >= o->snatch_min_frac * fpk && f[i] >= f[i - 1] && f[i] > f[i + 1])) {
            continue;
        }
        m = i + 1;
        while (m + 1 < n && f[m + 1] <= f[m]) {
            m++;
        }
        if (f[m] <= (1.0 - o->snatch_drop) * f[i] && m + 1 < n) {
            found = 1;
            *snatch = i;
        } else {
            i = m - 1; /* a wiggle: keep looking after it */
        }
    }
    if (!found) {
        errf(err, "%s: member %s (column f_%s): no detectable snatch peak: expected a local "
                  "maximum of at least %g x the trace's peak load (%g) followed by a drop of "
                  "at least %g %% and a later rise",
             where(src), member, member, o->snatch_min_frac, fpk, 100.0 * o->snatch_drop);
        return -1;
    }
    *ti = m;
    k = m;
    for (i = m; i < n; i++) {
        if (f[i] > f[k]) {
            k = i;
        }
    }
    if (!(f[k] >= (1.0 + o->peak_rise) * f[m]) || k == m) {
        errf(err, "%s: member %s (column f_%s): no detectable peak drag after the snatch: the "
                  "load after t_i = %g (%g) never exceeds %g x that value",
             where(src), member, member, tr->t[m], f[m], 1.0 + o->peak_rise);
        return -1;
    }
    if (n - 1 - k < o->min_tail) {
        errf(err, "%s: member %s (column f_%s): trace too short after peak drag at t = %g: "
                  "%zu samples follow it, need at least %zu to measure the steady drag area",
             where(src), member, member, tr->t[k], n - 1 - k, o->min_tail);
        return -1;
    }
    *tf = k;
    return 0;
}

int osfg_trace_analyze(const osfg_trace *tr, const osfg_meta *meta, size_t nmeta,
                       const osfg_analysis_opts *o, const char *src, osfg_summary *out,
                       char *err)
{
    size_t n = tr->n, j, i;
    double *buf, *sm, *scd, s_sum = 0.0, t_lo = HUGE_VAL, t_hi = -HUGE_VAL, rho_drop;
    size_t i_lo = 0, i_hi = 0;
    if (nmeta != tr->nmem || nmeta == 0) {
        errf(err, "%s: %zu members in the metadata, %zu in the trace", where(src), nmeta,
             tr->nmem);
        return -1;
    }
    if (n < o->min_samples) {
        errf(err, "%s: trace too short: %zu samples, need at least %zu", where(src), n,
             o->min_samples);
        return -1;
    }
    buf = malloc(2 * n * sizeof(double));
    if (buf == NULL) {
        errf(err, "%s: out of memory", where(src));
        return -1;
    }
    sm = buf;
    scd = buf + n;
    for (j = 0; j < nmeta; j++) {
        osfg_summary *s = &out[j];
        const double *f = tr->f[j];
        size_t a, b, tail0, cnt;
        double acc;
        memset(s, 0, sizeof(*s));
        memcpy(s->test, meta[j].test, OSF_NAME_LEN);
        memcpy(s->member, meta[j].member, OSF_NAME_LEN);
        if (strcmp(meta[j].member, tr->member[j]) != 0) {
            errf(err, "%s: member %zu is %s in the trace, %s in the metadata", where(src), j,
                 tr->member[j], meta[j].member);
            free(buf);
            return -1;
        }
        smooth(f, sm, n, o->smooth < 1 ? 1 : (o->smooth | 1u));
        if (detect(tr, sm, o, src, meta[j].member, &s->i_snatch, &a, &b, err) != 0) {
            free(buf);
            return -1;
        }
        s->i_i = a;
        s->i_f = b;
        s->t_snatch = tr->t[s->i_snatch];
        s->f_snatch = f[s->i_snatch];
        s->t_i = tr->t[a];
        s->t_f = tr->t[b];
        s->f_max = f[b];
        s->q_i = tr->q[a];
        s->v_i = tr->v[a];
        s->rho_i = tr->rho[a];
        s->h = meta[j].h;
        s->d_ref = sqrt(meta[j].reefing_ratio) * meta[j].d_0;
        /* steady drag area: mean F/q over the last tail_frac of the samples after t_f */
        if (meta[j].scd_steady > 0.0) {
            s->s = meta[j].scd_steady;
        } else {
            cnt = (size_t)((double)(n - 1 - b) * o->tail_frac);
            cnt = cnt < 1 ? 1 : cnt;
            tail0 = n - cnt;
            acc = 0.0;
            for (i = tail0; i < n; i++) {
                acc += f[i] / tr->q[i];
            }
            s->s = acc / (double)cnt;
        }
        if (!(s->s > 0.0)) {
            errf(err, "%s: member %s (column f_%s): steady drag area %g after peak drag is "
                      "not positive", where(src), s->member, s->member, s->s);
            free(buf);
            return -1;
        }
        s_sum += s->s;
        if (tr->t[a] < t_lo) {
            t_lo = tr->t[a];
            i_lo = a;
        }
        if (tr->t[b] > t_hi) {
            t_hi = tr->t[b];
            i_hi = b;
        }
    }
    /* one density per drop: the time mean over [earliest t_i, latest t_f] (Eq. 2) */
    rho_drop = trapz(tr->t, tr->rho, i_lo, i_hi) / (tr->t[i_hi] - tr->t[i_lo]);
    for (j = 0; j < nmeta; j++) {
        osfg_summary *s = &out[j];
        const double *f = tr->f[j];
        size_t a = s->i_i, b = s->i_f;
        double dt = s->t_f - s->t_i, share = s->s / s_sum;
        for (i = a; i <= b; i++) {
            scd[i] = f[i] / tr->q[i];
            sm[i] = cos(tr->gamma[i]);
        }
        s->rho = rho_drop;
        s->mass = meta[j].total_mass * share;                  /* Eq. 3 */
        s->r_m = rho_drop * pow(s->s, 1.5) / s->mass;           /* Eq. 2 */
        s->n_fill = dt * s->v_i / s->d_ref;
        s->c_k = s->f_max / (s->q_i * s->s);
        s->i_eq14 = trapz(tr->t, f, a, b) / (s->f_max * dt);
        s->i_eq15 = s->q_i * trapz(tr->t, scd, a, b) / (s->f_max * dt);
        s->cos_gamma = trapz(tr->t, sm, a, b) / dt;
        s->s_fb = tr->f_fb[a] * share / s->q_i;
        if (s->s_fb > 0.0) {
            for (i = a; i <= b; i++) {
                scd[i] = fabs(tr->f_fb[i]) * share;
            }
            s->i_fb = trapz(tr->t, scd, a, b) / (s->q_i * s->s_fb * dt); /* Eq. 11 */
        } else {
            s->s_fb = 0.0;
            s->i_fb = 0.0;
        }
    }
    free(buf);
    return 0;
}

const char osfg_summary_header[] =
    "test,member,h,d_ref,v_i,r_m,n_fill,scd_steady,c_k,i_chute,scd_forebody,i_forebody,"
    "cos_gamma";

void osfg_summary_write(FILE *f, const osfg_summary *s, size_t n)
{
    size_t j;
    fprintf(f, "%s\n", osfg_summary_header);
    for (j = 0; j < n; j++) {
        fprintf(f, "%s,%s,%.6g,%.7g,%.7g,%.7g,%.6g,%.7g,%.6g,%.6g,", s[j].test, s[j].member,
                s[j].h, s[j].d_ref, s[j].v_i, s[j].r_m, s[j].n_fill, s[j].s, s[j].c_k,
                s[j].i_eq15);
        if (s[j].s_fb > 0.0) {
            fprintf(f, "%.6g,%.6g,", s[j].s_fb, s[j].i_fb);
        } else {
            fprintf(f, "NGD,NGD,");
        }
        fprintf(f, "%.8g\n", s[j].cos_gamma);
    }
}

void osfg_report_write(FILE *f, const osfg_summary *s, size_t n)
{
    size_t j;
    fprintf(f, "test,member,t_snatch,f_snatch,t_i,t_f,f_max,v_i,q_i,rho_i,rho,mass,d_ref,"
               "scd_steady,r_m,n_fill,c_k,i_chute_eq14,i_chute_eq15,scd_forebody,i_forebody,"
               "cos_gamma\n");
    for (j = 0; j < n; j++) {
        const osfg_summary *x = &s[j];
        fprintf(f,
                "%s,%s,%.6f,%.7g,%.6f,%.6f,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.6g,"
                "%.6g,%.6g,%.6g,%.6g,%.6g,%.8g\n",
                x->test, x->member, x->t_snatch, x->f_snatch, x->t_i, x->t_f, x->f_max, x->v_i,
                x->q_i, x->rho_i, x->rho, x->mass, x->d_ref, x->s, x->r_m, x->n_fill, x->c_k,
                x->i_eq14, x->i_eq15, x->s_fb, x->i_fb, x->cos_gamma);
    }
}

/* ================================================================== simulator */

int osfg_sim_preset(osfg_sim_cfg *c, const char *stage)
{
    /* Three profiles per stage: the members differ in fill distance and growth exponent,
     * like the drop-to-drop scatter of n_fill and I in Tables 1 and 3. */
    static const double mains_fd[3] = {17.0, 19.5, 22.0}, mains_p[3] = {1.6, 1.4, 1.8};
    static const double drog_fd[3] = {4.6, 5.2, 4.9}, drog_p[3] = {1.3, 1.5, 1.4};
    size_t j;
    memset(c, 0, sizeof(*c));
    c->g = 9.80665;
    c->rho_scale = 1.0;
    c->dt = 1.0e-4;
    c->dt_out = 1.0e-3;
    c->t_max = 30.0;
    c->gamma0 = 0.0;
    if (strcmp(stage, "mains") == 0) {
        /* CPAS-like 1st-stage mains under the PCDTV: D_0 116 ft, D_ref 22.9 ft, S 330 ft^2,
         * 20,000 lb suspended, line stretch at 3,000 m and 83 m/s (272 ft/s). */
        snprintf(c->test, sizeof(c->test), "SIM-M");
        c->nmem = 3;
        c->total_mass = 9072.0;
        c->s_fb = 3.0 * 3.7; /* 40 ft^2 share per member */
        c->alt0 = 3000.0;
        c->v0 = 83.0;
        for (j = 0; j < 3; j++) {
            osfg_sim_member *m = &c->mem[j];
            snprintf(m->name, sizeof(m->name), "SN%zu", j + 1);
            m->d_0 = 35.357;
            m->reefing_ratio = 0.039; /* sqrt -> D_ref 6.98 m = 22.9 ft */
            m->h = 0.5;
            m->s = 30.66;             /* 330 ft^2 */
            m->s0_frac = 0.03;
            m->fill_dist = mains_fd[j];
            m->fill_exp = mains_p[j];
            m->m_c = 60.0;
            m->dv_ls = 8.0;
            m->line_len = 35.0;
            m->snatch_period = 0.15;
            m->snatch_zeta = 0.6;
        }
        return 0;
    }
    if (strcmp(stage, "drogues") == 0) {
        /* CPAS-like 1st-stage drogues: D_0 23 ft, D_ref 15.8 ft, S 120 ft^2, 2 members,
         * line stretch at 5,000 m and 131 m/s (430 ft/s). */
        snprintf(c->test, sizeof(c->test), "SIM-D");
        c->nmem = 2;
        c->total_mass = 9072.0;
        c->s_fb = 2.0 * 1.51; /* 16.3 ft^2 share per member */
        c->alt0 = 5000.0;
        c->v0 = 131.0;
        for (j = 0; j < 2; j++) {
            osfg_sim_member *m = &c->mem[j];
            snprintf(m->name, sizeof(m->name), "SN%zu", j + 4);
            m->d_0 = 7.010;
            m->reefing_ratio = 0.472; /* D_ref 4.82 m = 15.8 ft */
            m->h = 1.8;
            m->s = 11.15;             /* 120 ft^2 */
            m->s0_frac = 0.05;
            m->fill_dist = drog_fd[j];
            m->fill_exp = drog_p[j];
            m->m_c = 20.0;
            m->dv_ls = 10.0;
            m->line_len = 15.0;
            m->snatch_period = 0.06;
            m->snatch_zeta = 0.6;
            m->overshoot = 0.35;   /* peak drag area 1.35 S, like C_k ~ 1.4 in Table 3 */
            m->overshoot_len = 0.4;
        }
        return 0;
    }
    return -1;
}

/* State layout: payload x, z, vx, vz, then per member canopy x, z, vx, vz, distance. */
#define SP 4
#define SM 5
#define NSTATE (SP + SM * OSFG_MAX_MEMBERS)

typedef struct {
    const osfg_sim_cfg *c;
    double k[OSFG_MAX_MEMBERS], cd[OSFG_MAX_MEMBERS]; /* line stiffness, damping */
    double d_ref[OSFG_MAX_MEMBERS];
    int inflating[OSFG_MAX_MEMBERS];
    double v_fill[OSFG_MAX_MEMBERS]; /* fill_time model: the payload speed at t_i */
    double m_payload;
} sim_ctx;

static double member_scd(const sim_ctx *x, size_t j, double dist)
{
    const osfg_sim_member *m = &x->c->mem[j];
    double xi;
    if (!x->inflating[j]) {
        return m->s0_frac * m->s;
    }
    xi = dist / (m->fill_dist * x->d_ref[j]);
    xi = xi < 0.0 ? 0.0 : xi;
    if (xi >= 1.0) {
        /* over-inflation bump after the fill distance, then the steady S */
        if (m->overshoot > 0.0 && xi < 1.0 + m->overshoot_len) {
            return m->s * (1.0 + m->overshoot * sin(3.14159265358979323846 * (xi - 1.0) /
                                                    m->overshoot_len));
        }
        return m->s;
    }
    return m->s * (m->s0_frac + (1.0 - m->s0_frac) * pow(xi, m->fill_exp));
}

static double density(const sim_ctx *x, double z)
{
    return x->c->rho_scale * osfg_atmos_rho(z);
}

/* Riser tension of member j, and the unit vector payload -> canopy. */
static double tension(const sim_ctx *x, const double *s, size_t j, double *ux, double *uz)
{
    const double *cj = s + SP + SM * j;
    double dx = cj[0] - s[0], dz = cj[1] - s[1];
    double len = sqrt(dx * dx + dz * dz), e, edot, t;
    if (len <= 0.0) {
        *ux = 0.0;
        *uz = 1.0;
        return 0.0;
    }
    *ux = dx / len;
    *uz = dz / len;
    e = len - x->c->mem[j].line_len;
    if (e <= 0.0) {
        return 0.0;
    }
    edot = (cj[2] - s[2]) * *ux + (cj[3] - s[3]) * *uz;
    t = x->k[j] * e + x->cd[j] * edot;
    return t > 0.0 ? t : 0.0;
}

static void deriv(const sim_ctx *x, const double *s, double *ds)
{
    const osfg_sim_cfg *c = x->c;
    double rho = density(x, s[1]);
    double v = sqrt(s[2] * s[2] + s[3] * s[3]);
    double fx = -0.5 * rho * v * c->s_fb * s[2];
    double fz = -0.5 * rho * v * c->s_fb * s[3] - x->m_payload * c->g;
    size_t j;
    for (j = 0; j < c->nmem; j++) {
        const double *cj = s + SP + SM * j;
        double *dj = ds + SP + SM * j;
        double ux, uz, t = tension(x, s, j, &ux, &uz);
        double vc = sqrt(cj[2] * cj[2] + cj[3] * cj[3]);
        double dq = 0.5 * rho * vc * member_scd(x, j, cj[4]);
        double mc = c->mem[j].m_c;
        fx += t * ux;
        fz += t * uz;
        dj[0] = cj[2];
        dj[1] = cj[3];
        dj[2] = (-dq * cj[2] - t * ux) / mc;
        dj[3] = (-dq * cj[3] - t * uz) / mc - c->g;
        /* distance through the air; or, fill_time model, V_i (t - t_i): fixed n_fill */
        dj[4] = x->inflating[j] ? (c->fill_time ? x->v_fill[j] : vc) : 0.0;
    }
    ds[0] = s[2];
    ds[1] = s[3];
    ds[2] = fx / x->m_payload;
    ds[3] = fz / x->m_payload;
}

static void rk4(const sim_ctx *x, double *s, size_t ns, double h)
{
    double k1[NSTATE], k2[NSTATE], k3[NSTATE], k4[NSTATE], w[NSTATE];
    size_t i;
    deriv(x, s, k1);
    for (i = 0; i < ns; i++) {
        w[i] = s[i] + 0.5 * h * k1[i];
    }
    deriv(x, w, k2);
    for (i = 0; i < ns; i++) {
        w[i] = s[i] + 0.5 * h * k2[i];
    }
    deriv(x, w, k3);
    for (i = 0; i < ns; i++) {
        w[i] = s[i] + h * k3[i];
    }
    deriv(x, w, k4);
    for (i = 0; i < ns; i++) {
        s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

static int check_cfg(const osfg_sim_cfg *c, char *err)
{
    size_t j;
    double mc = 0.0;
    if (c->nmem < 1 || c->nmem > OSFG_MAX_MEMBERS) {
        errf(err, "members: %zu, expected 1 to %d", c->nmem, OSFG_MAX_MEMBERS);
        return -1;
    }
    if (!(c->dt > 0.0 && c->dt <= 1e-3) || !(c->dt_out >= c->dt) || !(c->t_max > 0.0)) {
        errf(err, "time step %g s must be in (0, 1e-3], the sample spacing %g s >= it", c->dt,
             c->dt_out);
        return -1;
    }
    if (!(c->v0 > 0.0) || !(c->gamma0 >= 0.0 && c->gamma0 <= 1.5707963267948966)) {
        errf(err, "line-stretch speed %g m/s must be > 0 and the flight angle %g rad in "
                  "[0, pi/2]", c->v0, c->gamma0);
        return -1;
    }
    if (!(c->alt0 >= 0.0 && c->alt0 <= 30000.0) || !(c->rho_scale > 0.0) || !(c->g >= 0.0) ||
        !(c->s_fb >= 0.0)) {
        errf(err, "altitude %g m must be in [0, 30000], density scale %g > 0, g %g >= 0, "
                  "forebody drag area %g >= 0", c->alt0, c->rho_scale, c->g, c->s_fb);
        return -1;
    }
    for (j = 0; j < c->nmem; j++) {
        const osfg_sim_member *m = &c->mem[j];
        if (!(m->d_0 > 0.0 && m->reefing_ratio > 0.0 && m->reefing_ratio <= 1.0 &&
              m->s > 0.0 && m->s0_frac >= 0.0 && m->s0_frac < 1.0 && m->fill_dist > 0.0 &&
              m->fill_exp > 0.0 && m->m_c > 0.0 && m->dv_ls >= 0.0 && m->line_len > 0.0 &&
              m->snatch_period > 0.0 && m->snatch_zeta >= 0.0)) {
            errf(err, "member %s: every parameter must be positive (s0_frac in [0, 1), "
                      "reefing ratio in (0, 1])", m->name);
            return -1;
        }
        mc += m->m_c;
    }
    if (!(c->total_mass > mc)) {
        errf(err, "total mass %g kg must exceed the canopies' %g kg", c->total_mass, mc);
        return -1;
    }
    return 0;
}

int osfg_sim_run(const osfg_sim_cfg *c, osfg_sim_result *res, osfg_trace *tr, char *err)
{
    sim_ctx x;
    double s[NSTATE];
    size_t ns = SP + SM * c->nmem, j;
    double t = 0.0, t_stop = -1.0;
    double tprev[OSFG_MAX_MEMBERS], rising[OSFG_MAX_MEMBERS], peaked[OSFG_MAX_MEMBERS];
    double int_t[OSFG_MAX_MEMBERS], int_s[OSFG_MAX_MEMBERS], prev_s[OSFG_MAX_MEMBERS];
    double ex, ez;
    long step = 0, out_every;
    int done = 0;
    if (check_cfg(c, err) != 0) {
        return -1;
    }
    memset(&x, 0, sizeof(x));
    memset(res, 0, sizeof(*res));
    x.c = c;
    x.m_payload = c->total_mass;
    for (j = 0; j < c->nmem; j++) {
        const osfg_sim_member *m = &c->mem[j];
        double w = 2.0 * 3.14159265358979323846 / m->snatch_period;
        x.k[j] = m->m_c * w * w;
        x.cd[j] = 2.0 * m->snatch_zeta * sqrt(x.k[j] * m->m_c);
        x.d_ref[j] = sqrt(m->reefing_ratio) * m->d_0;
        x.m_payload -= m->m_c;
        tprev[j] = 0.0;
        rising[j] = 0.0;
        peaked[j] = 0.0;
        int_t[j] = int_s[j] = 0.0;
        prev_s[j] = 0.0;
    }
    /* line stretch: velocity along (sin g, -cos g); canopies L behind, slower by dv_ls */
    ex = sin(c->gamma0);
    ez = -cos(c->gamma0);
    s[0] = 0.0;
    s[1] = c->alt0;
    s[2] = c->v0 * ex;
    s[3] = c->v0 * ez;
    for (j = 0; j < c->nmem; j++) {
        double *cj = s + SP + SM * j;
        const osfg_sim_member *m = &c->mem[j];
        cj[0] = s[0] - m->line_len * ex;
        cj[1] = s[1] - m->line_len * ez;
        cj[2] = (c->v0 - m->dv_ls) * ex;
        cj[3] = (c->v0 - m->dv_ls) * ez;
        cj[4] = 0.0;
    }
    res->v_ls = c->v0;
    res->rho_ls = density(&x, c->alt0);
    res->gamma_ls = c->gamma0;
    out_every = lround(c->dt_out / c->dt);
    if (out_every < 1) {
        out_every = 1;
    }
    if (tr != NULL) {
        osfg_trace_init(tr, c->nmem);
        for (j = 0; j < c->nmem; j++) {
            memcpy(tr->member[j], c->mem[j].name, OSF_NAME_LEN);
        }
    }
    while (!done) {
        double rho = density(&x, s[1]);
        double v = sqrt(s[2] * s[2] + s[3] * s[3]);
        double q = 0.5 * rho * v * v;
        double f[OSFG_MAX_MEMBERS];
        int all_full = 1;
        for (j = 0; j < c->nmem; j++) {
            double ux, uz;
            osfg_sim_truth *m = &res->m[j];
            double scd = member_scd(&x, j, s[SP + SM * j + 4]);
            f[j] = tension(&x, s, j, &ux, &uz);
            if (x.inflating[j]) {
                /* running integrals from t_i (trapezoid, same step as the integrator) */
                int_t[j] += 0.5 * (f[j] + tprev[j]) * c->dt;
                int_s[j] += 0.5 * (scd + prev_s[j]) * c->dt;
                if (f[j] > m->f_max) {
                    m->f_max = f[j];
                    m->t_f = t;
                    m->i_eq14 = int_t[j];
                    m->i_eq15 = int_s[j];
                }
                if (m->t_full == 0.0 && s[SP + SM * j + 4] >= (1.0 + c->mem[j].overshoot_len *
                                                               (c->mem[j].overshoot > 0.0)) *
                                                                  c->mem[j].fill_dist *
                                                                  x.d_ref[j]) {
                    m->t_full = t;
                }
                if (m->t_full == 0.0) {
                    all_full = 0;
                }
            } else {
                all_full = 0;
                /* snatch: rising load, its first peak, then the minimum after it */
                if (step > 0 && f[j] > tprev[j]) {
                    if (peaked[j] != 0.0) {
                        x.inflating[j] = 1; /* the previous sample was the minimum */
                        x.v_fill[j] = v;
                        m->t_i = t;
                        m->v_i = v;
                        m->q_i = q;
                        m->rho_i = rho;
                        m->s_fb_share = c->s_fb / (double)c->nmem;
                        int_t[j] = 0.0;
                        int_s[j] = 0.0;
                        scd = member_scd(&x, j, 0.0);
                    }
                    rising[j] = 1.0;
                } else if (step > 0 && f[j] < tprev[j] && rising[j] != 0.0 && peaked[j] == 0.0) {
                    peaked[j] = 1.0;
                    m->f_snatch = tprev[j];
                }
            }
            tprev[j] = f[j];
            prev_s[j] = scd;
        }
        if (tr != NULL && step % out_every == 0) {
            double gam = atan2(fabs(s[2]), -s[3]);
            if (osfg_trace_push(tr, t, q, v, rho, gam, q * c->s_fb, f, 0) != 0) {
                errf(err, "out of memory at t = %g s", t);
                osfg_trace_free(tr);
                return -1;
            }
        }
        if (all_full && t_stop < 0.0) {
            double tf = 0.0;
            for (j = 0; j < c->nmem; j++) {
                double d = res->m[j].t_full - res->m[j].t_i;
                tf = d > tf ? d : tf;
            }
            t_stop = t + (0.6 * tf > 0.5 ? 0.6 * tf : 0.5);
        }
        if (t_stop >= 0.0 && t >= t_stop) {
            break;
        }
        if (t >= c->t_max || s[1] <= 0.0) {
            errf(err, "%s before every member was fully open (t = %.3f s, altitude %.0f m)",
                 s[1] <= 0.0 ? "reached the ground" : "time limit reached", t, s[1]);
            if (tr != NULL) {
                osfg_trace_free(tr);
            }
            return -1;
        }
        rk4(&x, s, ns, c->dt);
        step++;
        t = (double)step * c->dt;
    }
    res->t_end = t;
    for (j = 0; j < c->nmem; j++) {
        osfg_sim_truth *m = &res->m[j];
        double d = m->t_f - m->t_i;
        m->n_fill = d * m->v_i / x.d_ref[j];
        m->c_k = m->f_max / (m->q_i * c->mem[j].s);
        m->i_eq14 = m->i_eq14 / (m->f_max * d);
        m->i_eq15 = m->q_i * m->i_eq15 / (m->f_max * d);
    }
    return 0;
}

void osfg_sim_write_meta(FILE *f, const osfg_sim_cfg *c, osfg_units u)
{
    size_t j;
    double lf = u == OSFG_US ? 1.0 / OSFH_FT : 1.0, mf = u == OSFG_US ? 1.0 / OSFH_SLUG : 1.0;
    fprintf(f, "test,member,d_0,reefing_ratio,h,total_mass\n");
    for (j = 0; j < c->nmem; j++) {
        fprintf(f, "%s,%s,%.9g,%.9g,%.6g,%.9g\n", c->test, c->mem[j].name, c->mem[j].d_0 * lf,
                c->mem[j].reefing_ratio, c->mem[j].h, c->total_mass * mf);
    }
}

void osfg_trace_to_us(osfg_trace *tr)
{
    size_t i, j;
    double pf = OSFH_FT * OSFH_FT / OSFH_LBF; /* Pa -> lbf/ft^2 */
    for (i = 0; i < tr->n; i++) {
        tr->q[i] *= pf;
        tr->v[i] /= OSFH_FT;
        tr->rho[i] /= OSFH_SLUGFT3;
        tr->f_fb[i] /= OSFH_LBF;
        for (j = 0; j < tr->nmem; j++) {
            tr->f[j][i] /= OSFH_LBF;
        }
    }
}

/* ================================================================== random, statistics */

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

void osfg_rng_seed(osfg_rng *r, uint64_t seed)
{
    int i;
    for (i = 0; i < 4; i++) {
        r->s[i] = splitmix64(&seed);
    }
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

uint64_t osfg_rng_u64(osfg_rng *r)
{
    uint64_t *s = r->s;
    uint64_t res = rotl(s[1] * 5u, 7) * 9u, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return res;
}

double osfg_rng_uniform(osfg_rng *r)
{
    return (double)(osfg_rng_u64(r) >> 11) * (1.0 / 9007199254740992.0);
}

double osfg_rng_normal(osfg_rng *r)
{
    double u, v, s;
    do { /* rejection: expected 1.27 rounds; the generator's period bounds it in practice */
        u = 2.0 * osfg_rng_uniform(r) - 1.0;
        v = 2.0 * osfg_rng_uniform(r) - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    return u * sqrt(-2.0 * log(s) / s);
}

double osfg_percentile_sorted(const double *x, size_t n, double p)
{
    double pos, fr;
    size_t k;
    if (n == 0) {
        return NAN;
    }
    pos = p / 100.0 * (double)(n - 1);
    if (pos <= 0.0) {
        return x[0];
    }
    k = (size_t)pos;
    if (k >= n - 1) {
        return x[n - 1];
    }
    fr = pos - (double)k;
    return x[k] + fr * (x[k + 1] - x[k]);
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void osfg_sort(double *x, size_t n)
{
    qsort(x, n, sizeof(double), cmp_d);
}

/* ================================================================== flight table */

int osfg_table_read(const char *path, osf_table *t, char *err)
{
    size_t len = 0;
    char e[256];
    osf_diag d;
    osf_status st;
    uint8_t *img = osfh_read_file(path, OSF_IMAGE_MAX_BYTES + 1u, &len, e, sizeof(e));
    if (img == NULL) {
        errf(err, "%s", e);
        return -1;
    }
    st = osf_table_load(img, len, t, &d);
    free(img);
    if (st != OSF_OK) {
        errf(err, "%s: table refused: %s (field %s, profile %d, offset %u)", path,
             osf_status_name(st), osf_field_name(d.field), (int)d.profile,
             (unsigned)d.offset);
        return -1;
    }
    return 0;
}

/* ================================================================== Monte Carlo */

const double osfg_mc_pct[OSFG_MC_NPCT] = {50.0, 90.0, 99.0, 99.87};

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double clip(double x, double lo, double hi, size_t *count)
{
    if (x < lo) {
        (*count)++;
        return lo;
    }
    if (x > hi) {
        (*count)++;
        return hi;
    }
    return x;
}

void osfg_mc_free(osfg_mc_result *r)
{
    free(r->hist);
    r->hist = NULL;
}

int osfg_mc_run(const osf_table *t, const osfg_mc_cfg *c, osfg_mc_result *r, char *err)
{
    size_t nm = c->members, rows = c->members + 1, i, j, k, acc = 0;
    double *val, s15[OSF_MAX_PROFILES], t0 = now_s(), t1;
    double vlo = osfh_d_speed(t->v_i_min), vhi = osfh_d_speed(t->v_i_max);
    double rlo = osfh_d_density(t->rho_min), rhi = osfh_d_density(t->rho_max);
    double ghi = osfh_d_angle(t->gamma_max), m0 = osfh_d_param(t->mass);
    osfg_rng g;
    memset(r, 0, sizeof(*r));
    if (nm < 1 || nm > OSFG_MAX_MEMBERS || c->samples < 1 || c->bins < 1 ||
        t->magic_ok != OSF_TABLE_VALID || t->count == 0) {
        errf(err, "Monte Carlo: members %zu (1..%d), samples %zu, bins %zu must be >= 1 and "
                  "the table loaded", nm, OSFG_MAX_MEMBERS, c->samples, c->bins);
        return -1;
    }
    if (!(c->v_mean > 0.0) || !(c->v_sd >= 0.0) || !(c->alt_sd >= 0.0) ||
        !(c->rho_sd_frac >= 0.0) || !(c->gamma_sd >= 0.0) || !(c->mass_sd_frac >= 0.0) ||
        !(c->mass_sd_frac < 0.3) || !(c->rho_sd_frac < 0.3)) {
        errf(err, "Monte Carlo: v_mean must be > 0, every spread >= 0, the mass and density "
                  "fractions < 0.3");
        return -1;
    }
    val = malloc(rows * c->samples * sizeof(double));
    r->hist = calloc(rows * c->bins, sizeof(size_t));
    if (val == NULL || r->hist == NULL) {
        free(val);
        osfg_mc_free(r);
        errf(err, "Monte Carlo: out of memory for %zu samples", c->samples);
        return -1;
    }
    for (k = 0; k < t->count; k++) {
        s15[k] = pow(osfh_d_param(t->profile[k].s), 1.5);
    }
    r->members = nm;
    r->bins = c->bins;
    osfg_rng_seed(&g, c->seed);
    for (i = 0; i < c->samples; i++) {
        double v = clip(c->v_mean + c->v_sd * osfg_rng_normal(&g), vlo, vhi, &r->clipped);
        double alt = c->alt_mean + c->alt_sd * osfg_rng_normal(&g);
        double rho = clip(osfg_atmos_rho(alt) * (1.0 + c->rho_sd_frac * osfg_rng_normal(&g)),
                          rlo, rhi, &r->clipped);
        double gam = clip(fabs(c->gamma_sd * osfg_rng_normal(&g)), 0.0, ghi, &r->clipped);
        double m = m0 * (1.0 + c->mass_sd_frac * osfg_rng_normal(&g));
        double *row = val + acc * rows, fmax = 0.0;
        osf_input in;
        int ok = 1;
        in.v_i_mps = osfh_speed(v);
        in.rho_kgpm3 = osfh_density(rho);
        in.gamma_from_vertical_rad = osfh_angle(gam);
        for (j = 0; j < nm; j++) {
            osf_profile_result pr;
            uint32_t pk = (uint32_t)(osfg_rng_uniform(&g) * (double)t->count);
            double f;
            pk = pk < t->count ? pk : t->count - 1u;
            r->profile_draws[pk]++;
            if (osf_profile_at(t, pk, &in, osfh_ratio(rho * s15[pk] / m), &pr) != OSF_OK) {
                ok = 0;
                continue;
            }
            f = osfh_d_force(pr.f_max);
            row[j] = f;
            fmax = f > fmax ? f : fmax;
        }
        if (!ok) {
            r->rejected++;
            continue;
        }
        row[nm] = fmax;
        acc++;
    }
    t1 = now_s();
    r->accepted = acc;
    if (acc == 0) {
        free(val);
        osfg_mc_free(r);
        errf(err, "Monte Carlo: every sample was rejected (Z outside the computable range)");
        return -1;
    }
    {
        /* percentiles per row: transpose one row at a time into a scratch column */
        double *col = malloc(acc * sizeof(double)), hi = 0.0, lo = HUGE_VAL;
        if (col == NULL) {
            free(val);
            osfg_mc_free(r);
            errf(err, "Monte Carlo: out of memory");
            return -1;
        }
        for (i = 0; i < acc * rows; i++) {
            hi = val[i] > hi ? val[i] : hi;
            lo = val[i] < lo ? val[i] : lo;
        }
        r->h_lo = lo;
        r->h_width = (hi - lo) / (double)c->bins;
        for (j = 0; j < rows; j++) {
            double sum = 0.0;
            for (i = 0; i < acc; i++) {
                double x = val[i * rows + j];
                size_t b = r->h_width > 0.0 ? (size_t)((x - lo) / r->h_width) : 0;
                col[i] = x;
                sum += x;
                r->hist[j * c->bins + (b < c->bins ? b : c->bins - 1)]++;
            }
            osfg_sort(col, acc);
            for (k = 0; k < OSFG_MC_NPCT; k++) {
                r->pct[j][k] = osfg_percentile_sorted(col, acc, osfg_mc_pct[k]);
            }
            r->mean[j] = sum / (double)acc;
            r->min[j] = col[0];
            r->max[j] = col[acc - 1];
        }
        free(col);
    }
    free(val);
    r->seconds_sampling = t1 - t0;
    r->seconds_total = now_s() - t0;
    return 0;
}

int osfg_table_from_summary(const osfg_summary *s, size_t n, double mass_per_member,
                            double v_lo, double v_hi, double r_lo, double r_hi, osf_table *t,
                            char *err)
{
    osfh_table h;
    uint8_t img[OSF_IMAGE_MAX_BYTES];
    size_t j, len;
    osf_diag d;
    osf_status st;
    if (n == 0 || n > OSF_MAX_PROFILES) {
        errf(err, "table: %zu profiles, expected 1 to %d", n, OSF_MAX_PROFILES);
        return -1;
    }
    osfh_table_defaults(&h);
    snprintf(h.stage, sizeof(h.stage), "sim");
    h.mass = mass_per_member;
    h.v_i_min = v_lo;
    h.v_i_max = v_hi;
    h.rho_min = r_lo;
    h.rho_max = r_hi;
    for (j = 0; j < n; j++) {
        osfh_drop dr;
        osfh_recon rc;
        osfh_profile *p = &h.p[j];
        memset(&dr, 0, sizeof(dr));
        memcpy(dr.test, s[j].test, OSF_NAME_LEN);
        memcpy(dr.member, s[j].member, OSF_NAME_LEN);
        dr.h = s[j].h;
        dr.d_ref = s[j].d_ref;
        dr.v_i = s[j].v_i;
        dr.r_m = s[j].r_m;
        dr.n_fill = s[j].n_fill;
        dr.s = s[j].s;
        dr.c_k = s[j].c_k;
        dr.i_chute = s[j].i_eq15;
        dr.s_fb = s[j].s_fb;
        dr.i_fb = s[j].i_fb;
        dr.cos_gamma = s[j].cos_gamma;
        rc = osfh_reconstruct(&dr, OSFH_G_SI);
        if (!rc.ok) {
            errf(err, "table: %s %s: Eq. 13 has no real root (discriminant %g)", s[j].test,
                 s[j].member, rc.disc);
            return -1;
        }
        memcpy(p->test, s[j].test, OSF_NAME_LEN);
        memcpy(p->member, s[j].member, OSF_NAME_LEN);
        p->h = dr.h;
        p->d_ref = dr.d_ref;
        p->s = dr.s;
        p->n_fill = dr.n_fill;
        p->i_chute = dr.i_chute;
        p->c_z = rc.c_z;
        p->s_fb = dr.s_fb;
        p->i_fb = dr.i_fb;
        p->r_m_test = dr.r_m;
        p->v_i_test = dr.v_i;
        p->c_k_test = dr.c_k;
        p->cos_gamma_test = dr.cos_gamma > 1.0 ? 1.0 : dr.cos_gamma;
    }
    h.count = (unsigned)n;
    len = osfh_image_encode(&h, img, sizeof(img));
    if (len == 0) {
        errf(err, "table: image encoding failed");
        return -1;
    }
    st = osf_table_load(img, len, t, &d);
    if (st != OSF_OK) {
        errf(err, "table: refused by the flight module: %s (field %s, profile %d)",
             osf_status_name(st), osf_field_name(d.field), (int)d.profile);
        return -1;
    }
    return 0;
}

int osfg_closed_loop(const osf_table *t, const osfg_sim_cfg *c, osfg_sim_result *res,
                     osfg_cl_point *pts, char *err)
{
    size_t j;
    osf_input in;
    if (osfg_sim_run(c, res, NULL, err) != 0) {
        return -1;
    }
    in.v_i_mps = osfh_speed(res->v_ls);
    in.rho_kgpm3 = osfh_density(res->rho_ls);
    in.gamma_from_vertical_rad = osfh_angle(res->gamma_ls);
    for (j = 0; j < c->nmem; j++) {
        osfg_cl_point *q = &pts[j];
        osf_profile_result pr;
        const osf_profile *p;
        uint32_t k;
        memset(q, 0, sizeof(*q));
        q->profile = -1;
        for (k = 0; k < t->count; k++) {
            if (strcmp(t->profile[k].member, c->mem[j].name) == 0) {
                q->profile = (int)k;
                break;
            }
        }
        if (q->profile < 0) {
            errf(err, "closed loop: the table has no profile for member %s", c->mem[j].name);
            return -1;
        }
        p = &t->profile[q->profile];
        q->r_m = res->rho_ls * pow(osfh_d_param(p->s), 1.5) / (c->total_mass / (double)c->nmem);
        q->r_m_test = osfh_d_param(p->r_m_test);
        q->c_k_sim = res->m[j].c_k;
        q->f_sim = res->m[j].f_max;
        q->status = osf_profile_at(t, (uint32_t)q->profile, &in, osfh_ratio(q->r_m), &pr);
        if (q->status == OSF_OK) {
            q->z = osfh_d_ratio(pr.z);
            q->c_k_pred = osfh_d_ratio(pr.c_k);
            q->f_pred = osfh_d_force(pr.f_max);
            q->flags = pr.flags;
            q->error = q->f_pred / q->f_sim - 1.0;
        }
    }
    return 0;
}

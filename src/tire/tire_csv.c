// Tables and sweeps for the "chassis tire eval|sweep" command: batch evaluation of a CSV
// file, grid sweeps into a result struct, its CSV writer, and the small parsers of
// "start:stop:count" and "a,b,c" arguments.
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tire/tire_internal.h"

#define CSV_LINE_MAX 4096
#define CSV_MAX_COLS 5

static char* trim(char* s) {
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r'))
        s[--n] = '\0';
    return s;
}

// strict decimal number: the whole text, finite
static int parse_double(const char* s, double* v) {
    if (!*s)
        return 0;
    char* end;
    errno = 0;
    *v = strtod(s, &end);
    if (end == s || *end || errno == ERANGE || !isfinite(*v))
        return 0;
    // strtod also takes "inf", "nan", hex: only plain decimals here
    for (const char* p = s; *p; p++)
        if (!(isdigit((unsigned char)*p) || *p == '.' || *p == 'e' || *p == 'E' || *p == '+' ||
              *p == '-'))
            return 0;
    return 1;
}

// read a line; 1 line, 0 end, -1 too long
static int read_line(FILE* in, char* buf, size_t size) {
    if (!fgets(buf, (int)size, in))
        return 0;
    size_t n = strlen(buf);
    if (n == size - 1 && buf[n - 1] != '\n' && !feof(in))
        return -1;
    if (n > 0 && buf[n - 1] == '\n')
        buf[n - 1] = '\0';
    return 1;
}

static const char* const col_names[CSV_MAX_COLS] = {"fz_N", "kappa", "alpha_rad", "gamma_rad",
                                                    "vx_mps"};

ch_status ch_tire_eval_csv(const ch_tire* t, FILE* in, const char* in_name, FILE* out,
                           ch_error* err) {
    if (!t || !in || !out)
        return ch_error_set(err, CH_E_INVALID_ARG, in_name, 0, NULL, "tire or stream is NULL");
    if (t->kind == CH_TIRE_NONE)
        return ch_error_set(err, CH_E_INVALID_ARG, in_name, 0, NULL, "the tire has no model");
    char buf[CSV_LINE_MAX];
    int line = 0, rc;
    // header: the names of the columns, in any order
    do {
        rc = read_line(in, buf, sizeof buf);
        line++;
    } while (rc == 1 && (buf[0] == '#' || !*trim(buf)));
    if (rc == 0)
        return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, NULL,
                            "empty input: expected a header naming fz_N, kappa, alpha_rad, "
                            "gamma_rad [, vx_mps]");
    if (rc < 0)
        return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, NULL, "line too long");
    int map[CSV_MAX_COLS]; // column j of the file holds quantity map[j]
    int have[CSV_MAX_COLS] = {0};
    int ncol = 0;
    char* save = NULL;
    for (char* tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        char* name = trim(tok);
        int k = -1;
        for (int q = 0; q < CSV_MAX_COLS; q++)
            if (strcmp(name, col_names[q]) == 0)
                k = q;
        if (k < 0)
            return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, name,
                                "unknown column '%s' (expected fz_N, kappa, alpha_rad, "
                                "gamma_rad, vx_mps)",
                                name);
        if (have[k])
            return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, name,
                                "column '%s' appears twice", name);
        if (ncol >= CSV_MAX_COLS)
            return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, NULL, "too many columns");
        have[k] = 1;
        map[ncol++] = k;
    }
    for (int q = 0; q < 4; q++)
        if (!have[q])
            return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, col_names[q],
                                "missing column '%s'", col_names[q]);
    // output header: the input columns, then the results
    for (int j = 0; j < ncol; j++)
        fprintf(out, "%s%s", j ? "," : "", col_names[map[j]]);
    fprintf(out, ",fx_N,fy_N,mz_Nm,mx_Nm,my_Nm\n");
    double vx0 = ch_tire_default_vx(t);
    while ((rc = read_line(in, buf, sizeof buf)) != 0) {
        line++;
        if (rc < 0)
            return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, NULL, "line too long");
        char* s = trim(buf);
        if (!*s || *s == '#')
            continue;
        double v[CSV_MAX_COLS] = {0, 0, 0, 0, vx0};
        int j = 0;
        char* p = s;
        for (;;) {
            char* comma = strchr(p, ',');
            if (comma)
                *comma = '\0';
            char* field = trim(p);
            if (j >= ncol)
                return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, NULL,
                                    "more fields than the %d columns of the header", ncol);
            double x;
            if (!parse_double(field, &x))
                return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, col_names[map[j]],
                                    "bad number '%s'", field);
            v[map[j]] = x;
            j++;
            if (!comma)
                break;
            p = comma + 1;
        }
        if (j != ncol)
            return ch_error_set(err, CH_E_INVALID_INPUT, in_name, line, NULL,
                                "%d fields, the header has %d columns", j, ncol);
        ch_tire_input q = {v[0], v[1], v[2], v[3], v[4], 0.0, 0};
        ch_tire_output o;
        ch_tire_eval(t, &q, &o);
        for (int c = 0; c < ncol; c++)
            fprintf(out, "%s%.10g", c ? "," : "", v[map[c]]);
        fprintf(out, ",%.10g,%.10g,%.10g,%.10g,%.10g\n", o.fx + 0.0, o.fy + 0.0, o.mz + 0.0,
                o.mx + 0.0, o.my + 0.0); // + 0.0: a zero moment is written 0, not -0
        if (ferror(out))
            return ch_error_set(err, CH_E_IO, in_name, line, NULL, "write error");
    }
    if (ferror(in))
        return ch_error_set(err, CH_E_IO, in_name, line, NULL, "read error");
    if (fflush(out) != 0 || ferror(out))
        return ch_error_set(err, CH_E_IO, in_name, line, NULL, "write error");
    return CH_OK;
}

//---------------------------------- sweeps -------------------------------------------------------

ch_tire_sweep_opts ch_tire_sweep_opts_default(void) {
    ch_tire_sweep_opts o;
    memset(&o, 0, sizeof o);
    o.var = CH_TIRE_SWEEP_ALPHA;
    o.start = -0.3;
    o.stop = 0.3;
    o.count = 61;
    o.n_fz = 1;
    o.fz[0] = 4000.0;
    return o;
}

ch_status ch_tire_sweep_result_alloc(ch_tire_sweep_result* r, int capacity, ch_error* err) {
    if (!r || capacity < 1)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL, "capacity must be positive");
    memset(r, 0, sizeof *r);
    size_t n = (size_t)capacity;
    double* block = ch_malloc(6 * n * sizeof(double));
    if (!block)
        return ch_error_set(err, CH_E_NOMEM, NULL, 0, NULL, "out of memory");
    r->x = block;
    r->fx = block + n;
    r->fy = block + 2 * n;
    r->mz = block + 3 * n;
    r->mx = block + 4 * n;
    r->my = block + 5 * n;
    r->capacity = capacity;
    r->owned = 1;
    return CH_OK;
}

void ch_tire_sweep_result_free(ch_tire_sweep_result* r) {
    if (!r || !r->owned)
        return;
    ch_free(r->x);
    r->x = r->fx = r->fy = r->mz = r->mx = r->my = NULL;
    r->capacity = 0;
    r->owned = 0;
}

ch_status ch_tire_sweep(const ch_tire* t, const ch_tire_sweep_opts* o, ch_tire_sweep_result* r,
                        ch_error* err) {
    if (!t || !o || !r || t->kind == CH_TIRE_NONE)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL, "no tire, options or result");
    if (o->count < 1)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, "count", "must be at least 1 (got %d)",
                            o->count);
    if (o->n_fz < 1 || o->n_fz > CH_TIRE_SWEEP_MAX_LOADS)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, "fz", "1 to %d loads (got %d)",
                            CH_TIRE_SWEEP_MAX_LOADS, o->n_fz);
    if (!isfinite(o->start) || !isfinite(o->stop) || !isfinite(o->kappa) || !isfinite(o->alpha) ||
        !isfinite(o->gamma) || !isfinite(o->vx))
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL, "non-finite sweep value");
    for (int j = 0; j < o->n_fz; j++)
        if (!isfinite(o->fz[j]))
            return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, "fz", "non-finite load");
    long need = (long)o->count * o->n_fz;
    if (need > r->capacity || !r->x || !r->fx || !r->fy || !r->mz || !r->mx || !r->my)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL,
                            "result holds %d points, the sweep needs %ld", r->capacity, need);
    double vx = o->vx != 0.0 ? o->vx : ch_tire_default_vx(t);
    r->count = o->count;
    r->n_fz = o->n_fz;
    r->flags = 0;
    for (int j = 0; j < o->n_fz; j++) {
        r->fz[j] = o->fz[j];
        for (int i = 0; i < o->count; i++) {
            double x =
                o->count == 1 ? o->start : o->start + (o->stop - o->start) * i / (o->count - 1);
            ch_tire_input in = {o->fz[j], o->kappa, o->alpha, o->gamma, vx, 0.0, 0};
            if (o->var == CH_TIRE_SWEEP_ALPHA)
                in.alpha = x;
            else
                in.kappa = x;
            ch_tire_output out;
            ch_tire_eval(t, &in, &out);
            long k = (long)j * o->count + i;
            r->x[k] = x;
            r->fx[k] = out.fx;
            r->fy[k] = out.fy;
            r->mz[k] = out.mz;
            r->mx[k] = out.mx;
            r->my[k] = out.my;
            r->flags |= out.flags;
        }
    }
    return CH_OK;
}

ch_status ch_tire_sweep_write_csv(const ch_tire_sweep_result* r, ch_tire_sweep_var var, FILE* out,
                                  ch_error* err) {
    if (!r || !out)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL, "result or stream is NULL");
    fprintf(out, "fz_N,%s,fx_N,fy_N,mz_Nm,mx_Nm,my_Nm\n",
            var == CH_TIRE_SWEEP_ALPHA ? "alpha_rad" : "kappa");
    for (int j = 0; j < r->n_fz; j++)
        for (int i = 0; i < r->count; i++) {
            long k = (long)j * r->count + i;
            fprintf(out, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", r->fz[j], r->x[k],
                    r->fx[k] + 0.0, r->fy[k] + 0.0, r->mz[k] + 0.0, r->mx[k] + 0.0,
                    r->my[k] + 0.0); // no -0
        }
    if (fflush(out) != 0 || ferror(out))
        return ch_error_set(err, CH_E_IO, NULL, 0, NULL, "write error");
    return CH_OK;
}

//---------------------------------- argument parsers ---------------------------------------------

ch_status ch_tire_parse_range(const char* text, double* start, double* stop, int* count,
                              ch_error* err) {
    if (!text || !start || !stop || !count)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL, "NULL argument");
    char buf[256];
    if (strlen(text) >= sizeof buf)
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "range too long");
    snprintf(buf, sizeof buf, "%s", text);
    char* c1 = strchr(buf, ':');
    char* c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c1 || !c2 || strchr(c2 + 1, ':'))
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                            "expected start:stop:count, got '%s'", text);
    *c1 = *c2 = '\0';
    double a, b, n;
    if (!parse_double(trim(buf), &a) || !parse_double(trim(c1 + 1), &b) ||
        !parse_double(trim(c2 + 1), &n))
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                            "expected numbers in start:stop:count, got '%s'", text);
    if (n < 1 || n != floor(n) || n > 1e7)
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                            "count must be a whole number from 1 to 10^7, got '%s'", trim(c2 + 1));
    *start = a;
    *stop = b;
    *count = (int)n;
    return CH_OK;
}

ch_status ch_tire_parse_list(const char* text, double* values, int max, int* n, ch_error* err) {
    if (!text || !values || !n || max < 1)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL, "NULL argument");
    *n = 0;
    const char* p = text;
    for (;;) {
        const char* comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        char item[128];
        if (len >= sizeof item)
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "item too long");
        memcpy(item, p, len);
        item[len] = '\0';
        double v;
        char* s = trim(item);
        if (!*s)
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "empty item in '%s'", text);
        if (!parse_double(s, &v))
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "bad number '%s'", s);
        if (*n >= max)
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                                "more than %d values in '%s'", max, text);
        values[(*n)++] = v;
        if (!comma)
            break;
        p = comma + 1;
    }
    return CH_OK;
}

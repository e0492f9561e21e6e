// Streaming JSON writer.
#include "chassis/json.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

char* ch_format_double(double value, char* buf, size_t size) {
    value += 0.0; // -0 (a zero moment of a side that has none) is written 0
    int digits = 1;
    for (; digits <= 17; digits++) {
        snprintf(buf, size, "%.*g", digits, value);
        if (strtod(buf, NULL) == value)
            break;
    }
    // %g writes 2100 as 2.1e+03: in the usual range write it out plainly
    double mag = fabs(value);
    if (strchr(buf, 'e') && mag >= 1e-4 && mag < 1e15) {
        int decimals = digits - 1 - (int)floor(log10(mag));
        snprintf(buf, size, "%.*f", decimals > 0 ? decimals : 0, value);
    }
    return buf;
}

void ch_json_start(ch_json* j, FILE* out) {
    memset(j, 0, sizeof *j);
    j->out = out;
}

static void indent(ch_json* j) {
    for (int i = 0; i < j->depth; i++)
        fputs("  ", j->out);
}

static void write_string(FILE* f, const char* s) {
    fputc('"', f);
    for (const unsigned char* p = (const unsigned char*)(s ? s : ""); *p; p++) {
        switch (*p) {
        case '"':
            fputs("\\\"", f);
            break;
        case '\\':
            fputs("\\\\", f);
            break;
        case '\n':
            fputs("\\n", f);
            break;
        case '\r':
            fputs("\\r", f);
            break;
        case '\t':
            fputs("\\t", f);
            break;
        default:
            if (*p < 0x20)
                fprintf(f, "\\u%04x", *p);
            else
                fputc(*p, f);
        }
    }
    fputc('"', f);
}

// the separator, indentation and key before a value
static void member(ch_json* j, const char* key) {
    if (j->depth > 0) {
        fputs(j->count[j->depth] > 0 ? ",\n" : "\n", j->out);
        indent(j);
    }
    j->count[j->depth]++;
    if (key) {
        write_string(j->out, key);
        fputs(": ", j->out);
    }
}

static void json_open(ch_json* j, const char* key, char c) {
    member(j, key);
    fputc(c, j->out);
    if (j->depth + 1 >= CH_JSON_MAX_DEPTH) {
        j->failed = 1;
        return;
    }
    j->depth++;
    j->count[j->depth] = 0;
}

static void json_close(ch_json* j, char c) {
    if (j->depth == 0)
        return;
    int empty = j->count[j->depth] == 0;
    j->depth--;
    if (!empty) {
        fputc('\n', j->out);
        indent(j);
    }
    fputc(c, j->out);
}

void ch_json_object_begin(ch_json* j, const char* key) {
    json_open(j, key, '{');
}

void ch_json_object_end(ch_json* j) {
    json_close(j, '}');
}

void ch_json_array_begin(ch_json* j, const char* key) {
    json_open(j, key, '[');
}

void ch_json_array_end(ch_json* j) {
    json_close(j, ']');
}

void ch_json_number(ch_json* j, const char* key, double value) {
    member(j, key);
    if (!isfinite(value)) {
        fputs("null", j->out);
        return;
    }
    char buf[40];
    fputs(ch_format_double(value, buf, sizeof buf), j->out);
}

void ch_json_int(ch_json* j, const char* key, long value) {
    member(j, key);
    fprintf(j->out, "%ld", value);
}

void ch_json_bool(ch_json* j, const char* key, int value) {
    member(j, key);
    fputs(value ? "true" : "false", j->out);
}

void ch_json_null(ch_json* j, const char* key) {
    member(j, key);
    fputs("null", j->out);
}

void ch_json_string(ch_json* j, const char* key, const char* value) {
    member(j, key);
    write_string(j->out, value);
}

void ch_json_numbers(ch_json* j, const char* key, const double* x, int n) {
    ch_json_array_begin(j, key);
    for (int i = 0; i < n; i++)
        ch_json_number(j, NULL, x[i]);
    ch_json_array_end(j);
}

ch_status ch_json_finish(ch_json* j) {
    while (j->depth > 0)
        json_close(j, '}');
    fputc('\n', j->out);
    if (fflush(j->out) != 0 || ferror(j->out) || j->failed)
        return CH_E_IO;
    return CH_OK;
}

// Shared pieces of the command: errors, exit codes, loading, whole-or-nothing output.
#include "cli/cli.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int cli_exit_code(ch_status s) {
    switch (s) {
    case CH_OK:
        return CLI_OK;
    case CH_E_INVALID_INPUT:
    case CH_E_IO:
        return CLI_INPUT;
    case CH_E_INVALID_ARG:
        return CLI_USAGE;
    default:
        return CLI_ANALYSIS;
    }
}

int cli_fail(const ch_error* err) {
    char line[1024];
    fprintf(stderr, "%s\n", ch_error_format(err, line, sizeof line));
    return cli_exit_code(err->code);
}

int cli_usage_error(const char* command, const char* fmt, ...) {
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fprintf(stderr, "chassis %s: %s (see 'chassis %s --help')\n", command, msg, command);
    return CLI_USAGE;
}

int cli_load(const char* name, const cli_common* c, ch_vehicle** out) {
    ch_error err;
    ch_error_clear(&err);
    ch_status s = ch_vehicle_load(name, c ? c->sets : NULL, c ? c->n_sets : 0, out, &err);
    if (s != CH_OK)
        return cli_fail(&err);
    return CLI_OK;
}

int cli_output_open(cli_output* o, const char* path) {
    memset(o, 0, sizeof *o);
    if (!path || strcmp(path, "-") == 0) {
        o->f = open_memstream(&o->buf, &o->len);
        return o->f ? 0 : -1;
    }
    snprintf(o->path, sizeof o->path, "%s", path);
    snprintf(o->tmp, sizeof o->tmp, "%s.tmp%ld", path, (long)getpid());
    o->f = fopen(o->tmp, "wb");
    if (!o->f)
        fprintf(stderr, "%s: cannot write: %s\n", path, strerror(errno));
    return o->f ? 0 : -1;
}

int cli_output_commit(cli_output* o) {
    if (!o->f)
        return -1;
    int bad = ferror(o->f);
    if (fclose(o->f) != 0)
        bad = 1;
    o->f = NULL;
    if (!o->path[0]) {
        if (!bad && o->len > 0 && fwrite(o->buf, 1, o->len, stdout) != o->len)
            bad = 1;
        if (fflush(stdout) != 0)
            bad = 1;
        free(o->buf);
        o->buf = NULL;
        return bad ? -1 : 0;
    }
    if (bad || rename(o->tmp, o->path) != 0) {
        fprintf(stderr, "%s: cannot write: %s\n", o->path, strerror(errno));
        unlink(o->tmp);
        return -1;
    }
    return 0;
}

void cli_output_abort(cli_output* o) {
    if (o->f)
        fclose(o->f);
    o->f = NULL;
    if (o->path[0])
        unlink(o->tmp);
    free(o->buf);
    o->buf = NULL;
}

int cli_write_whole(const char* path, cli_writer write, const void* result, int json) {
    cli_output o;
    if (cli_output_open(&o, path) != 0)
        return -1;
    if (write(result, json, o.f) != CH_OK) {
        if (o.path[0])
            fprintf(stderr, "%s: cannot write\n", o.path);
        cli_output_abort(&o);
        return -1;
    }
    return cli_output_commit(&o);
}

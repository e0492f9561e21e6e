// The chassis command: shared option handling, error reporting and safe output.
// Each subcommand lives in its own file and only calls the public library.
#ifndef CHASSIS_CLI_H
#define CHASSIS_CLI_H

#include <stdio.h>

#include "chassis/chassis.h"

// exit codes (DESIGN §5)
enum { CLI_OK = 0, CLI_ANALYSIS = 1, CLI_USAGE = 2, CLI_INPUT = 3 };

#define CLI_MAX_SETS 64

// the options every analysis command takes
typedef struct cli_common {
    int json;                       // --json: machine-readable result on stdout
    const char* csv;                // --csv FILE: the curves
    const char* plot;               // --plot FILE or DIR
    const char* sets[CLI_MAX_SETS]; // --set key=value
    int n_sets;
} cli_common;

typedef struct cli_command {
    const char* name;
    int (*run)(int argc, char** argv);
    const char* summary;
} cli_command;

// the subcommands
int cli_vehicles(int argc, char** argv);
int cli_show(int argc, char** argv);
int cli_schema(int argc, char** argv);
int cli_report(int argc, char** argv);
int cli_tire(int argc, char** argv);
int cli_handling(int argc, char** argv);
int cli_ride(int argc, char** argv);
int cli_perf(int argc, char** argv);
int cli_cycle(int argc, char** argv);
int cli_brake(int argc, char** argv);

/// Print err as one line on stderr and return the exit code for its status.
int cli_fail(const ch_error* err);
/// A usage error: one line on stderr, exit code 2.
int cli_usage_error(const char* command, const char* fmt, ...) CH_PRINTF(2, 3);
/// The exit code for a status.
int cli_exit_code(ch_status s);
/// Load VEHICLE with the --set overrides; on failure print the error and return its exit code.
int cli_load(const char* name, const cli_common* c, ch_vehicle** out);

/// Output that appears whole or not at all: a memory stream for stdout, a temporary file
/// renamed into place for files.
typedef struct cli_output {
    FILE* f;
    char* buf; // memory stream (stdout)
    size_t len;
    char path[1024]; // target file, "" for stdout
    char tmp[1040];
} cli_output;

int cli_output_open(cli_output* o, const char* path); // path NULL or "-": stdout; returns 0 or -1
int cli_output_commit(cli_output* o);                 // write/rename; returns 0 or -1
void cli_output_abort(cli_output* o);                 // discard

/// A result's writer: the text or, with json set, the JSON form (a CSV writer ignores json).
typedef ch_status (*cli_writer)(const void* result, int json, FILE* f);
/// Write result whole or not at all to path (NULL or "-": stdout) through write: open, write,
/// commit, or discard on any failure (a file's failure is reported on stderr). 0 or -1.
int cli_write_whole(const char* path, cli_writer write, const void* result, int json);

// a command's own option: --name VALUE (or --name=VALUE), or a flag --name
typedef struct cli_option {
    const char* name; // long name without dashes
    char short_name;  // 0 for none
    int takes_value;
    const char** value; // where the value goes (takes_value)
    int* flag;          // set to 1 (flags)
} cli_option;

// what parsing gave: positional arguments and whether help was asked for
typedef struct cli_args {
    const char* positional[16];
    int n_positional;
    int help;
} cli_args;

/// Parse argv (argv[0] is the command name) with the common options and the command's own
/// (opts, NULL-terminated by name). Returns 0, or the usage exit code after printing why.
int cli_parse(int argc, char** argv, const cli_option* opts, cli_common* common, cli_args* args);
#endif

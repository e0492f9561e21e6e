// chassis lap --list: the built-in tracks (the lap itself is a row of the registry).
#include "cli/cli.h"

#include <string.h>

int cli_lap_list(int argc, char** argv) {
    int json = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--json") == 0)
            json = 1;
        else
            return cli_usage_error("lap --list", "unexpected argument '%s'", argv[i]);
    }
    int n;
    const ch_lap_track_info* t = ch_lap_track_list(&n);
    if (json) {
        printf("{\"tracks\": [");
        for (int i = 0; i < n; i++)
            printf("%s{\"name\": \"%s\", \"description\": \"%s\"}", i ? ", " : "", t[i].name,
                   t[i].what);
        printf("]}\n");
        return CLI_OK;
    }
    for (int i = 0; i < n; i++)
        printf("%-16s %s\n", t[i].name, t[i].what);
    return CLI_OK;
}

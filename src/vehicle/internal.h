// Internal interfaces of the vehicle loader: binding YAML to the structs through the
// schema, --set overrides, cross-field validation and the ch. 20 derivations.
#ifndef CHASSIS_VEHICLE_INTERNAL_H
#define CHASSIS_VEHICLE_INTERNAL_H

#include <libfyaml.h>

#include "vehicle/schema.h"

typedef struct ch_bind_ctx {
    ch_vehicle* v;
    const char* file;      // file name for messages
    const char* base_dir;  // directory that relative paths are resolved against
    const char* set_text;  // the --set argument being applied, NULL while binding the file
    ch_error* err;
} ch_bind_ctx;

/// Set every field of a struct (and of its nested structs) to its schema default.
void ch_schema_apply_defaults(const ch_schema* s, void* base);

/// Bind a mapping node to a struct through its schema. path is the key path of the node.
ch_status ch_bind_mapping(ch_bind_ctx* ctx, const ch_schema* s, void* base, struct fy_node* node,
                          const char* path, int line);

/// Apply one "key.path=value" override (value in YAML syntax, e.g. "1500 kg" or "[4.1, 2.3]").
ch_status ch_bind_set(ch_bind_ctx* ctx, const char* assignment);

/// Record where a key is (for messages from later checks); silently ignores overflow.
void ch_vehicle_mark_key(ch_vehicle* v, const char* key, int line, int derived);
/// Record an assumption or source for a key.
ch_status ch_vehicle_add_note(ch_bind_ctx* ctx, const char* key, int line, const char* assumed,
                              const char* source);

/// Find the field and storage of a key path ("axles[1].track", "axles[rear].track").
/// On success *field and *ptr are set, canonical (CH_KEY_LEN bytes, nullable) gets the path
/// with numbered list entries; *parent_present is 0 when an optional section on the way is
/// absent. Returns CH_OK or CH_E_INVALID_INPUT with the reason in msg.
ch_status ch_schema_resolve(const ch_schema* root, void* base, const char* path,
                            const ch_field** field, void** ptr, char* coeff_name, size_t coeff_size,
                            int* parent_present, char* canonical, char* msg, size_t msg_size);

/// Give the axles that have no name their default names (front, rear, axle3, ...), so that
/// --set can name them before validation.
void ch_vehicle_name_axles(ch_vehicle* v);

/// Cross-field checks and resolution of derived values (NAN fields), then the ch. 20
/// quantities. Messages point at the key's line through the marks.
ch_status ch_vehicle_validate(ch_vehicle* v, ch_error* err);
ch_status ch_vehicle_derive(ch_vehicle* v, ch_error* err);
/// Checks that need the static loads: a sprung mass, a positive load on every axle and no
/// negative hitch load in both states; each tire's cornering stiffness at its load is positive.
ch_status ch_vehicle_check_loads(const ch_vehicle* v, ch_error* err);
ch_status ch_vehicle_check_tires(const ch_vehicle* v, ch_error* err);

/// Report a problem at a key: file and line come from the marks.
ch_status ch_vehicle_fail(const ch_vehicle* v, ch_error* err, const char* key, const char* fmt, ...)
    CH_PRINTF(4, 5);

#endif

/* strata.h — strata's public C API: nodes (a Conduit-like tree), Blueprint checks, and the
 * in-situ Session a solver opens once, publishes its mesh to every step and executes
 * actions on (docs/insitu.md walks through instrumenting a code).
 *
 * A solver describes what it publishes as a tree of named values, a strata_node, whose
 * leaves are strings, integers, doubles or arrays; the arrays may be the solver's own memory
 * (the *_external_* setters: never copied, never owned). docs/blueprint.md shows the tree a
 * mesh needs, with an example in C.
 *
 * Conventions, as in Embree's and Ascent's C APIs:
 *  - handles are opaque; strata_node_create() makes one, strata_node_destroy() frees it;
 *  - functions that can fail return an int status: STRATA_OK (0), or one of the
 *    strata_status codes below; functions that return a pointer return NULL on failure;
 *  - after a failure, strata_last_error() gives the message (the function's name, then
 *    what went wrong, naming the path concerned: "strata_blueprint_verify:
 *    fields/temperature/values: 3 values for 4 vertices"); it is per thread;
 *  - every function except strata_last_error(), strata_status_string() and
 *    strata_set_error_function() sets the thread's last error: to the message on failure,
 *    to "" on success, so the message always belongs to the thread's latest call;
 *  - no C++ exception ever leaves these functions;
 *  - paths join names with '/' ("coordsets/coords/values/x"); setting a path creates the
 *    objects on the way; "" names the node itself. Setting a value replaces what was there.
 *  - one node may be used by one thread at a time; different nodes by different threads.
 */
#ifndef STRATA_STRATA_H
#define STRATA_STRATA_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes: what every int-returning function (but the has_path query) returns. */
typedef enum strata_status {
  STRATA_OK = 0,                     /* success */
  STRATA_ERROR_INVALID_ARGUMENT = 1, /* a NULL handle, path or value, or an unusable stride */
  STRATA_ERROR_INPUT = 2,            /* bad input: JSON, a wrong type at a path, a mesh that does not convert */
  STRATA_ERROR_OUT_OF_MEMORY = 3,    /* an allocation failed */
  STRATA_ERROR_INTERNAL = 4          /* anything else: a bug in strata (please report it with the message) */
} strata_status;

/* A node of a tree: empty, an object (named children in insertion order), a list (unnamed
 * children in order, as Ascent's action lists) or a leaf. */
typedef struct strata_node strata_node;

/* An in-situ session: opened once by every rank of the solver, closed before MPI_Finalize. */
typedef struct strata_session strata_session;

/* Called on every failure, in the failing thread, after the last error is stored. */
typedef void (*strata_error_function)(void* user_data, int status, const char* message);

/* ---- Errors ---------------------------------------------------------------------------- */

/* This thread's last error ("" after a success); never NULL; valid until the thread's next strata call. */
const char* strata_last_error(void);

/* The name of a status code ("STRATA_ERROR_INPUT"); "unknown status" for other values. */
const char* strata_status_string(int status);

/* Installs a function called on every failure (NULL removes it); it must not throw or longjmp. */
void strata_set_error_function(strata_error_function function, void* user_data);

/* ---- Nodes ----------------------------------------------------------------------------- */

/* Creates an empty root node; NULL (and the last error) when out of memory. */
strata_node* strata_node_create(void);

/* Destroys a root node made by strata_node_create and all its children; NULL is ignored. */
void strata_node_destroy(strata_node* node);

/* Replaces the node's contents with parsed JSON; on bad JSON it is unchanged and the error names line and column. */
int strata_node_parse_json(strata_node* node, const char* json_text);

/* Sets the leaf at path to a copy of the NUL-terminated string value. */
int strata_node_set_path_char8_str(strata_node* node, const char* path, const char* value);

/* Sets the leaf at path to an integer (stored as int64). */
int strata_node_set_path_int32(strata_node* node, const char* path, int32_t value);

/* Sets the leaf at path to an integer. */
int strata_node_set_path_int64(strata_node* node, const char* path, int64_t value);

/* Sets the leaf at path to a double. */
int strata_node_set_path_float64(strata_node* node, const char* path, double value);

/* Zero copy: the leaf at path refers to count elements of the caller's memory, the first at
 * (char*)data + offset, each stride bytes after the previous one (stride 0 = packed). Never
 * copied nor freed: the caller keeps the memory alive, and unchanged while strata reads it,
 * for as long as the node (or a mesh made from it) is used. data may be NULL only when count
 * is 0; a non-zero stride must be at least the element's size. */

/* Sets the leaf at path to an external float64 array (zero copy; offset and stride in bytes). */
int strata_node_set_path_external_float64_ptr_detailed(strata_node* node, const char* path, double* data, size_t count,
                                                       size_t offset, size_t stride);

/* Sets the leaf at path to an external float32 array (zero copy; offset and stride in bytes). */
int strata_node_set_path_external_float32_ptr_detailed(strata_node* node, const char* path, float* data, size_t count,
                                                       size_t offset, size_t stride);

/* Sets the leaf at path to an external int32 array (zero copy; offset and stride in bytes). */
int strata_node_set_path_external_int32_ptr_detailed(strata_node* node, const char* path, int32_t* data, size_t count,
                                                     size_t offset, size_t stride);

/* Sets the leaf at path to an external int64 array (zero copy; offset and stride in bytes). */
int strata_node_set_path_external_int64_ptr_detailed(strata_node* node, const char* path, int64_t* data, size_t count,
                                                     size_t offset, size_t stride);

/* Child handles (from strata_node_append and strata_node_fetch) belong to the tree: valid until
 * that child, or a node above it, is removed, replaced (set or parsed again) or destroyed;
 * never pass them to strata_node_destroy. */

/* Appends an empty child to a list (an empty node becomes a list) and returns it; NULL on failure. */
strata_node* strata_node_append(strata_node* node);

/* The descendant at path, created (empty, with objects on the way) when missing; NULL on failure. */
strata_node* strata_node_fetch(strata_node* node, const char* path);

/* The number of children of an object or a list (0 for a leaf); 0 on a NULL node (which sets the last error). */
size_t strata_node_number_of_children(const strata_node* node);

/* The child at index (0-based, in order) of an object or a list; NULL past the last (Conduit's
 * conduit_node_child). */
strata_node* strata_node_child(strata_node* node, size_t index);

/* 1 when the node has a descendant at path, 0 when not or on a NULL argument (which sets the last error). */
int strata_node_has_path(const strata_node* node, const char* path);

/* Removes the descendant at path (STRATA_OK also when there was none). */
int strata_node_remove_path(strata_node* node, const char* path);

/* Reads the integer at path into *value (a float64 leaf holding an exact integer too). */
int strata_node_fetch_path_as_int64(const strata_node* node, const char* path, int64_t* value);

/* Reads the number at path into *value (an int64 leaf that a double holds exactly too). */
int strata_node_fetch_path_as_float64(const strata_node* node, const char* path, double* value);

/* The string at path, owned by the node (valid until that leaf is set again or removed); NULL on failure. */
const char* strata_node_fetch_path_as_char8_str(const strata_node* node, const char* path);

/* The tree as JSON (indent < 0: one line), in memory the caller frees with free(); NULL on failure. */
char* strata_node_to_json(const strata_node* node, int indent);

/* Prints the tree as indented JSON, and a newline, to stdout. */
int strata_node_print(const strata_node* node);

/* ---- Blueprint ------------------------------------------------------------------------- */

/* STRATA_OK when the mesh converts (topology NULL: the first), else STRATA_ERROR_INPUT, the error naming the path. */
int strata_blueprint_verify(const strata_node* mesh, const char* topology);

/* Verifies as above into info: info/valid (1 or 0), info/message (summary or error); STRATA_OK once info is set. */
int strata_blueprint_verify_info(const strata_node* mesh, const char* topology, strata_node* info);

/* ---- Sessions -------------------------------------------------------------------------- */
/* Collective: every rank of the session's communicator calls these in the same order.
 * With exceptions "catch" (the default) a failure on any rank returns the same non-zero
 * status and the same strata_last_error() on every rank, and the next call works. */

/* Opens a session on options (mpi_comm, actions_file, default_dir, exceptions, threads,
 * static_topology; docs/insitu.md). *session is NULL after a failure. */
int strata_open(strata_session** session, const strata_node* options);

/* Publishes this rank's part of the mesh (Conduit Mesh Blueprint); its arrays are read in
 * place, not copied, until the next publish or close. */
int strata_publish(strata_session* session, const strata_node* mesh);

/* Runs actions (an Ascent action list) on the published mesh; NULL or an empty node runs
 * the actions given at open (actions_file). */
int strata_execute(strata_session* session, const strata_node* actions);

/* Closes the session and frees it (NULL is ignored); MPI is left as the solver had it. */
int strata_close(strata_session* session);

/* ---- Steering (docs/insitu.md, "Steering") ---------------------------------------------- */
/* Queues a command for the running simulation: "pause", "resume", "step" (one step, then
 * paused again) or "stop". Not collective; callable from any thread (a viewer's). The
 * commands are read at step boundaries: the end of strata_execute and strata_poll. */
int strata_post_command(strata_session* session, const char* command);

/* Collective: waits up to timeout_s seconds for a command posted on rank 0, then reads every
 * rank's queued commands. What a paused solver calls in its wait loop. */
int strata_poll(strata_session* session, double timeout_s);

/* The run's state, the same on every rank, into state: "paused" and "stop" (int64 0 or 1)
 * and "commands" (a list of the commands read at the last boundaries, as strings). */
int strata_run_state(strata_session* session, strata_node* state);

#ifdef __cplusplus
}
#endif

#endif /* STRATA_STRATA_H */

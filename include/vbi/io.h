/* vbi/io.h: files that appear only when complete.
 *
 * Every output file is written under a fresh "<path>.<8 hex>.partial" and
 * renamed over <path> when it is whole, so a crash or an error never leaves
 * a half-written file that looks finished. The temporary name is created
 * exclusively (never an existing file, link or FIFO), and the rename
 * replaces a link at <path> instead of writing through it. */
#ifndef VBI_IO_H
#define VBI_IO_H

#include <stdbool.h>
#include <stdio.h>

#include "vbi/status.h"

typedef struct vbi_atomic_file {
    FILE *f;
    char path[1024];
    char partial_path[1056];
} vbi_atomic_file;

/* Creates "<path>.<8 hex>.partial" for writing (binary, mode 0666 less the
 * umask); fails if path is a folder. */
vbi_status vbi_atomic_open(vbi_atomic_file *af, const char *path, char *err, size_t errsz);

/* Flushes, closes and renames into place; on any failure removes the partial file. */
vbi_status vbi_atomic_commit(vbi_atomic_file *af, char *err, size_t errsz);

/* Closes and removes the partial file (after an error elsewhere). */
void vbi_atomic_abandon(vbi_atomic_file *af);

/* Writes text and a final newline to path through a .partial file. */
vbi_status vbi_write_text_file(const char *path, const char *text, char *err, size_t errsz);

/* Opens path for reading and appending (a journal) without following a link
 * at it: creates it exclusively when absent, refuses anything but a regular
 * file; *existed says whether it was there. */
vbi_status vbi_append_open(const char *path, FILE **out, bool *existed, char *err, size_t errsz);

/* Removes an earlier output file (a regular file or a link, never a
 * folder) so that a failed run cannot leave the previous run's file looking
 * like this one's. A missing file is fine. */
vbi_status vbi_remove_output(const char *path, char *err, size_t errsz);

/* Opens path for reading if it is a regular file of at most max_bytes (0:
 * any size). A folder, FIFO or device is refused (VBI_ERR_INPUT) instead of
 * read as an empty file or waited on; what names it in messages ("case
 * file"). Never blocks on opening. */
vbi_status vbi_input_open(const char *path, const char *what, double max_bytes, FILE **out,
                          char *err, size_t errsz);

/* vbi_input_open, then the whole file checked for NUL bytes (refused with
 * path:line) and rewound: for readers that take lines by length (getline). */
vbi_status vbi_text_open(const char *path, const char *what, double max_bytes, FILE **out,
                         char *err, size_t errsz);

/* vbi_input_line's answers other than a length. */
enum { VBI_LINE_TOO_LONG = -1, VBI_LINE_NUL = -2, VBI_LINE_ERROR = -3 };

/* Reads one line (with its '\n' when it has one) into buf, NUL-terminated,
 * and returns its length, 0 at the end of the file, or VBI_LINE_TOO_LONG
 * (size - 1 bytes did not hold it), VBI_LINE_NUL (a NUL byte in it,
 * a last line without a newline included) or VBI_LINE_ERROR (a read error,
 * which is never taken for the end of the file). The whole line is
 * consumed in every case. */
long vbi_input_line(FILE *f, char *buf, size_t size);

/* Creates a directory and its parents (as mkdir -p). */
vbi_status vbi_make_dirs(const char *path, char *err, size_t errsz);

/* Writes path_out = dir + "/" + name, failing if it does not fit. */
vbi_status vbi_join_path(char *out, size_t outsz, const char *dir, const char *name,
                         char *err, size_t errsz);

#endif

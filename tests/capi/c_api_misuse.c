/* Misuse of the C API (compiled as C99, run under ASan by scripts/sanitize.sh): NULL handles and
 * pointers, wrong sizes, calls after free, bad decks and bad values. Each must return its error
 * code and a message that says what was wrong, never crash.
 * usage: c_api_misuse DATA_DIR TMP_DIR */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "seatfe/seatfe.h"

static int failures = 0;

/* the call returns `status` and the last error contains `words` */
#define EXPECT(call, status, words)                                                          \
  do {                                                                                       \
    seatfe_status got_ = (call);                                                             \
    if (got_ != (status) || strstr(seatfe_last_error(), (words)) == NULL) {                  \
      ++failures;                                                                            \
      fprintf(stderr, "c_api_misuse:%d: %s gave %s '%s', expected %s with '%s'\n", __LINE__, \
              #call, seatfe_status_name(got_), seatfe_last_error(), #status, (words));       \
    }                                                                                        \
  } while (0)

#define OK(call)                                                             \
  do {                                                                       \
    seatfe_status got_ = (call);                                             \
    if (got_ != SEATFE_OK || seatfe_last_error()[0] != '\0') {               \
      ++failures;                                                            \
      fprintf(stderr, "c_api_misuse:%d: %s gave %s '%s'\n", __LINE__, #call, \
              seatfe_status_name(got_), seatfe_last_error());                \
    }                                                                        \
  } while (0)

static int write_file(const char* path, const char* text) {
  FILE* f = fopen(path, "w");
  if (!f) return 0;
  fputs(text, f);
  fclose(f);
  return 1;
}

int main(int argc, char** argv) {
  char path[4096], bad[4096];
  seatfe_model *m = NULL, *freed = NULL, *sentinel = (seatfe_model*)&failures;
  double u[3] = {0, 0, 0}, f[3];
  double* big;
  size_t n = 0, needed = 0;
  const char* name = NULL;
  long long ids[2];
  int rows = 0;
  if (argc != 3) {
    fprintf(stderr, "usage: c_api_misuse DATA_DIR TMP_DIR\n");
    return 2;
  }
  /* NULL arguments and handles */
  EXPECT(seatfe_load_deck(NULL, &m), SEATFE_ERROR_NULL_ARGUMENT, "deck path");
  if (m != NULL) ++failures, fprintf(stderr, "a failed load leaves *model NULL\n");
  EXPECT(seatfe_load_deck("x.k", NULL), SEATFE_ERROR_NULL_ARGUMENT, "model pointer");
  EXPECT(seatfe_node_count(NULL, &n), SEATFE_ERROR_INVALID_HANDLE, "NULL");
  EXPECT(seatfe_run(NULL, NULL, NULL), SEATFE_ERROR_INVALID_HANDLE, "seatfe_run");
  EXPECT(seatfe_cancel(NULL), SEATFE_ERROR_INVALID_HANDLE, "seatfe_cancel");
  EXPECT(seatfe_displacements(NULL, u, 3, &n), SEATFE_ERROR_INVALID_HANDLE, "handle");
  /* a pointer that was never a handle: refused without being read */
  EXPECT(seatfe_node_count(sentinel, &n), SEATFE_ERROR_INVALID_HANDLE, "not a live");
  EXPECT(seatfe_free(sentinel), SEATFE_ERROR_INVALID_HANDLE, "not a live");
  OK(seatfe_free(NULL));

  /* bad decks: a missing file, a malformed card (file and line named) */
  EXPECT(seatfe_load_deck("/nonexistent/deck.k", &m), SEATFE_ERROR_INPUT, "deck.k");
  if (m != NULL) ++failures, fprintf(stderr, "a failed load leaves *model NULL\n");
  snprintf(bad, sizeof bad, "%s/c_api_bad.k", argv[2]);
  if (!write_file(bad, "*KEYWORD\n*NODE\n1,0,0,zero\n*END\n")) return 2;
  EXPECT(seatfe_load_deck(bad, &m), SEATFE_ERROR_INPUT, "c_api_bad.k:3");
  snprintf(bad, sizeof bad, "%s/c_api_bad_scenario.toml", argv[2]);
  if (!write_file(bad, "[seat]\nspa_deg = \"flat\"\n")) return 2;
  EXPECT(seatfe_load_scenario(bad, argv[1], 0, &m), SEATFE_ERROR_INPUT, "c_api_bad_scenario.toml");
  EXPECT(seatfe_build_seating(0, 100, 174, 80, argv[1], 0, &m), SEATFE_ERROR_INVALID_ARGUMENT,
         "metres");
  EXPECT(seatfe_build_seating(0, 100, 1.74, 80, argv[1], 8, &m), SEATFE_ERROR_INVALID_ARGUMENT,
         "flags");
  EXPECT(seatfe_build_seating(0, 100, 1.74, 80, "/nonexistent", 0, &m), SEATFE_ERROR_INPUT,
         "/nonexistent");
  {
    const char* names[] = {"thigh_girth"};
    const double mm[] = {600.0};
    EXPECT(seatfe_build_seating_dims(0, 100, 1.74, 80, 1, names, mm, argv[1], 0, &m),
           SEATFE_ERROR_INPUT, "unknown body dimension \"thigh_girth\"");
    names[0] = "thigh_circumference";
    EXPECT(seatfe_build_seating_dims(0, 100, 1.74, 80, 1, names, NULL, argv[1], 0, &m),
           SEATFE_ERROR_NULL_ARGUMENT, "dimension values");
    if (m != NULL) ++failures, fprintf(stderr, "a failed build leaves *model NULL\n");
  }

  /* a good deck, used wrongly */
  snprintf(path, sizeof path, "%s/examples/foam_block_dead_load.k", argv[1]);
  OK(seatfe_load_deck(path, &m));
  OK(seatfe_model_name(m, &name));
  if (!name || strcmp(name, "foam_block_dead_load") != 0)
    ++failures, fprintf(stderr, "the model is named after the deck (%s)\n", name ? name : "NULL");
  EXPECT(seatfe_node_count(m, NULL), SEATFE_ERROR_NULL_ARGUMENT, "count");
  EXPECT(seatfe_displacements(m, u, 3, &needed), SEATFE_ERROR_NOT_AVAILABLE, "seatfe_run first");
  EXPECT(seatfe_set_solver(m, (seatfe_solver)7), SEATFE_ERROR_INVALID_ARGUMENT, "unknown solver");
  EXPECT(seatfe_set_end_time(m, -1.0), SEATFE_ERROR_INVALID_ARGUMENT, "end time");
  EXPECT(seatfe_set_threads(m, -2), SEATFE_ERROR_INVALID_ARGUMENT, "threads");
  OK(seatfe_node_ids(m, NULL, 0, &needed));
  if (needed < 8) ++failures, fprintf(stderr, "node ids: %zu\n", needed);
  EXPECT(seatfe_node_ids(m, ids, 2, &needed), SEATFE_ERROR_BUFFER_TOO_SMALL, "2 values");
  OK(seatfe_run(m, NULL, NULL));
  /* wrong sizes: a short array is refused and left alone, *needed tells the size */
  u[0] = 123.0;
  EXPECT(seatfe_displacements(m, u, 3, &needed), SEATFE_ERROR_BUFFER_TOO_SMALL, "are needed");
  if (u[0] != 123.0) ++failures, fprintf(stderr, "a short array was written to\n");
  OK(seatfe_node_count(m, &n));
  if (needed != 3 * n) ++failures, fprintf(stderr, "needed %zu for %zu nodes\n", needed, n);
  EXPECT(seatfe_displacements(m, NULL, 10, &needed), SEATFE_ERROR_NULL_ARGUMENT, "NULL array");
  big = (double*)malloc(needed * sizeof(double));
  OK(seatfe_displacements(m, big, needed, NULL));
  free(big);
  EXPECT(seatfe_reaction(m, 99, NULL, f), SEATFE_ERROR_INVALID_ARGUMENT, "index 99");
  EXPECT(seatfe_interface_force(m, 0, NULL, NULL, f, NULL), SEATFE_ERROR_INVALID_ARGUMENT,
         "0 interfaces");
  EXPECT(seatfe_reaction(m, 0, NULL, NULL), SEATFE_ERROR_NULL_ARGUMENT, "force");
  /* seating results of a deck */
  EXPECT(seatfe_support_force(m, SEATFE_SEAT_PAN, SEATFE_GLOBAL, f), SEATFE_ERROR_NOT_AVAILABLE,
         "not a seating model");
  EXPECT(seatfe_support_force(m, (seatfe_support)-1, SEATFE_GLOBAL, f), SEATFE_ERROR_NOT_AVAILABLE,
         "not a seating model");
  EXPECT(seatfe_pressure_map(m, SEATFE_SEAT_PAN, NULL, 0, &rows, NULL, NULL),
         SEATFE_ERROR_NOT_AVAILABLE, "not a seating model");
  EXPECT(seatfe_metric(m, "PP_SP_kPa", u), SEATFE_ERROR_NOT_AVAILABLE, "not a seating model");
  /* outputs that cannot be written */
  EXPECT(seatfe_write_vtu(m, "/nonexistent/dir/x.vtu"), SEATFE_ERROR_OUTPUT, "x.vtu");
  EXPECT(seatfe_write_deck(m, "/nonexistent/dir/x.k"), SEATFE_ERROR_OUTPUT, "x.k");
  EXPECT(seatfe_write_vtu(m, NULL), SEATFE_ERROR_NULL_ARGUMENT, "path");
  /* after free: every call is refused, a second free too */
  freed = m;
  OK(seatfe_free(m));
  EXPECT(seatfe_node_count(freed, &n), SEATFE_ERROR_INVALID_HANDLE, "already freed");
  EXPECT(seatfe_run(freed, NULL, NULL), SEATFE_ERROR_INVALID_HANDLE, "already freed");
  EXPECT(seatfe_displacements(freed, u, 3, &needed), SEATFE_ERROR_INVALID_HANDLE, "freed");
  EXPECT(seatfe_cancel(freed), SEATFE_ERROR_INVALID_HANDLE, "freed");
  EXPECT(seatfe_free(freed), SEATFE_ERROR_INVALID_HANDLE, "already freed");
  /* a successful call clears the last error */
  OK(seatfe_free(NULL));
  if (strcmp(seatfe_status_name(SEATFE_ERROR_BUSY), "SEATFE_ERROR_BUSY") != 0) ++failures;
  if (strcmp(seatfe_status_name((seatfe_status)1234), "unknown seatfe_status") != 0) ++failures;
  if (failures)
    fprintf(stderr, "c_api_misuse: %d check(s) failed\n", failures);
  else
    printf("c_api_misuse: all checks passed\n");
  return failures ? 1 : 0;
}

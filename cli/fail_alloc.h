/*
 * fail_alloc.h: the VIBRA_FAIL_ALLOC testing aid (fail_alloc.c), used by main.c only.
 */
#ifndef VIBRA_FAIL_ALLOC_H
#define VIBRA_FAIL_ALLOC_H

/* Run dispatch(argc, argv) as VIBRA_FAIL_ALLOC says (plainly when it is unset)
 * and return its exit status. */
int cli_fail_alloc_run(int (*dispatch)(int argc, char **argv), int argc, char **argv);

#endif

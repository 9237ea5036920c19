/*
 * check.h: the tests' one assertion.  check_near() prints label, got, want
 * and both tolerances, passes when |got - want| <= abs_tol + rel_tol |want|,
 * and counts failures; a test's main returns check_failures().
 * Header-only, usable from C99 and C++.
 */
#ifndef BN_TEST_CHECK_H
#define BN_TEST_CHECK_H
#include <math.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

static int bn_check_fail_count = 0;
static int bn_check_count = 0;
static int bn_check_verbose = 1;

static inline int check_near(const char *label, double got, double want, double abs_tol,
                      double rel_tol)
{
  double err = fabs(got - want);
  double tol = abs_tol + rel_tol * fabs(want);
  int ok = (err <= tol) && !isnan(got) && !isnan(want);
  ++bn_check_count;
  if (!ok) ++bn_check_fail_count;
  if (!ok || bn_check_verbose)
    printf("%s %-48s got % .15g want % .15g err %.3g tol %.3g\n", ok ? "ok  " : "FAIL",
           label, got, want, err, tol);
  return ok;
}

/* a boolean condition, printed like check_near */
static inline int check_true(const char *label, int cond)
{
  ++bn_check_count;
  if (!cond) ++bn_check_fail_count;
  printf("%s %s\n", cond ? "ok  " : "FAIL", label);
  return cond;
}

static inline int check_failures(void)
{
  printf("%d checks, %d failed\n", bn_check_count, bn_check_fail_count);
  return bn_check_fail_count;
}

#ifdef __cplusplus
}
#endif
#endif

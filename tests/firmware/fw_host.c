/*
 * fw_host: the host twin of the firmware example.  It runs exactly the
 * computation of the Cortex-M4F main (fw_run.c on fw_log.h, linked against
 * the host build of the core) and prints the same lines (fw_run.h).
 *
 *   fw_host                       print the host's lines
 *   fw_host --truth               also check the end attitude against the
 *                                 closed-form truth of the log
 *   fw_host --compare TARGET.txt  compare the target's lines (QEMU output)
 *                                 with the host's, per quantity with the
 *                                 bounds below; exit status = failures
 *
 * Bounds for target vs host (both float builds of the same source, same
 * input bits): the two differ only where their libm differ (newlib's sinf,
 * cosf, atan2f against glibc's, each within 1-2 ulp) and that rounding
 * difference then propagates through the filter.  A float's ulp at 1 is
 * 1.2e-7, so one ulp in an attitude angle is 1.2e-7 rad; the bounds allow
 * a hundred such ulps over the 1600 steps: attitude 2e-5 rad, drilling
 * angles 2e-5 rad, velocity 2e-5 m/s (100 ulp of the dv increments summed,
 * 3e-8 m/s each at 400 Hz, plus the filter's ZUPT corrections), position
 * 1e-4 m (a float position pair resolves 1e-8 rad = 0.06 m of latitude in
 * its high word, but the compensated pair tracks to well below a mm; 4 s
 * of a 2e-5 m/s velocity difference is 8e-5 m).  The measured differences
 * are printed so the margins can be seen (docs/firmware.md); measured when
 * this was written: position 5.6e-7 m, height 1.5e-7 m, velocity 3.4e-7
 * m/s, attitude 9.7e-8 rad, drilling angles 4.8e-7 rad.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "borenav/bn_math.h"
#include "fw_log.h"
#include "fw_run.h"

#define MAXL 64
#define NF 13 /* lat lon h vE vN vU q0 q1 q2 q3 inc azi gtf */

typedef struct {
  unsigned k;
  int st;
  unsigned flags, sflags;
  double v[NF];
} fw_epoch;

typedef struct {
  fw_epoch e[MAXL];
  int ne;
  unsigned counts[8];
  int have_counts;
  char lines[4 * MAXL][512];
  int nl;
} fw_out;

static double fw_hex(const char *tok)
{
  size_t n = strlen(tok);
  unsigned long long u = strtoull(tok, NULL, 16);
  if (n == 10) { /* 0x + 8: float bits */
    float f;
    unsigned int w = (unsigned int)u;
    memcpy(&f, &w, sizeof f);
    return (double)f;
  } else {
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
  }
}

static int fw_parse_line(fw_out *o, const char *s)
{
  char buf[512], *tok, *save = NULL;
  int i;
  if (o->nl < 4 * MAXL) {
    strncpy(o->lines[o->nl], s, 511);
    o->lines[o->nl++][511] = '\0';
  }
  strncpy(buf, s, sizeof buf - 1);
  buf[sizeof buf - 1] = '\0';
  if (buf[0] == 'E' && buf[1] == ' ' && o->ne < MAXL) {
    fw_epoch *e = &o->e[o->ne];
    tok = strtok_r(buf + 2, " \n", &save);
    if (!tok) return 0;
    e->k = (unsigned)strtoul(tok, NULL, 10);
    tok = strtok_r(NULL, " \n", &save);
    if (!tok) return 0;
    e->st = (int)strtol(tok, NULL, 10);
    tok = strtok_r(NULL, " \n", &save);
    if (!tok) return 0;
    e->flags = (unsigned)strtoul(tok, NULL, 10);
    for (i = 0; i < NF; ++i) {
      tok = strtok_r(NULL, " \n", &save);
      if (!tok) return 0;
      e->v[i] = fw_hex(tok);
    }
    tok = strtok_r(NULL, " \n", &save);
    if (!tok) return 0;
    e->sflags = (unsigned)strtoul(tok, NULL, 10);
    o->ne++;
  } else if (buf[0] == 'N' && buf[1] == ' ') {
    tok = strtok_r(buf + 2, " \n", &save);
    for (i = 0; i < 8 && tok; ++i, tok = strtok_r(NULL, " \n", &save))
      o->counts[i] = (unsigned)strtoul(tok, NULL, 10);
    o->have_counts = (i == 8);
  }
  return 1;
}

static void fw_host_line(void *ctx, const char *s)
{
  fw_out *o = (fw_out *)ctx;
  if (o) fw_parse_line(o, s);
  printf("%s\n", s);
}

/* rotation angle between two unit quaternions (rad): 2 atan2(|v|, |w|) of
 * conj(a) b = [w, v] (well conditioned for small angles, unlike acos of the
 * dot product, and insensitive to the norms' float rounding) */
static double fw_qangle(const double *a, const double *b)
{
  double w = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  double v1 = a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
  double v2 = a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1];
  double v3 = a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0];
  return 2.0 * atan2(sqrt(v1 * v1 + v2 * v2 + v3 * v3), fabs(w));
}

static double fw_wrap(double d)
{
  while (d > 3.14159265358979323846) d -= 2.0 * 3.14159265358979323846;
  while (d < -3.14159265358979323846) d += 2.0 * 3.14159265358979323846;
  return d;
}

static int fw_fail;
static void fw_check(const char *what, double got, double bound)
{
  int ok = got <= bound && got == got;
  if (!ok) fw_fail++;
  printf("%s %-52s %.3e (bound %.1e)\n", ok ? "ok  " : "FAIL", what, got, bound);
}

static int fw_compare(const fw_out *h, const char *path)
{
  static fw_out t;
  char line[512];
  FILE *f = fopen(path, "r");
  double dpos = 0, dh = 0, dvel = 0, datt = 0, dang = 0;
  int i, j, ln = 0;
  const double R = 6371000.0;
  if (!f) {
    fprintf(stderr, "%s:0: cannot open\n", path);
    return 1;
  }
  while (fgets(line, sizeof line, f)) {
    ++ln;
    line[strcspn(line, "\r\n")] = '\0';
    if (!fw_parse_line(&t, line) || (line[0] == 'E' && t.ne == 0)) {
      fprintf(stderr, "%s:%d: malformed E line\n", path, ln);
      fclose(f);
      return 1;
    }
  }
  fclose(f);
  printf("--- target (%s) vs host: %d and %d output epochs\n", path, t.ne, h->ne);
  if (t.ne != h->ne || t.ne == 0) {
    printf("FAIL number of output epochs differs or is zero\n");
    return 1;
  }
  for (i = 0; i < t.ne; ++i) {
    const fw_epoch *a = &t.e[i], *b = &h->e[i];
    double d;
    if (a->k != b->k || a->st != b->st || a->flags != b->flags || a->sflags != b->sflags) {
      printf("FAIL epoch %d: sample, status or flags differ (%u %d %u %u vs %u %d %u %u)\n", i,
             a->k, a->st, a->flags, a->sflags, b->k, b->st, b->flags, b->sflags);
      fw_fail++;
    }
    d = hypot((a->v[0] - b->v[0]) * R, (a->v[1] - b->v[1]) * R * cos(b->v[0]));
    if (d > dpos) dpos = d;
    d = fabs(a->v[2] - b->v[2]);
    if (d > dh) dh = d;
    for (j = 3; j < 6; ++j) {
      d = fabs(a->v[j] - b->v[j]);
      if (d > dvel) dvel = d;
    }
    d = fw_qangle(a->v + 6, b->v + 6);
    if (d > datt) datt = d;
    for (j = 10; j < 13; ++j) {
      d = fabs(fw_wrap(a->v[j] - b->v[j]));
      if (d > dang) dang = d;
    }
  }
  fw_check("max horizontal position difference (m)", dpos, 1e-4);
  fw_check("max height difference (m)", dh, 1e-4);
  fw_check("max velocity component difference (m/s)", dvel, 2e-5);
  fw_check("max attitude difference (rad)", datt, 2e-5);
  fw_check("max drilling-angle difference (inc, azi, gtf) (rad)", dang, 2e-5);
  if (!t.have_counts || memcmp(t.counts, h->counts, sizeof t.counts) != 0) {
    printf("FAIL update counts differ (samples, zupt, zaru, height, axial, borehole, rejected, predict)\n");
    fw_fail++;
  } else {
    printf("ok   update counts equal (samples %u, zupt %u, zaru %u, height %u, axial %u, borehole %u, "
           "rejected %u, predict %u)\n", t.counts[0], t.counts[1], t.counts[2], t.counts[3],
           t.counts[4], t.counts[5], t.counts[6], t.counts[7]);
  }
  {
    const fw_epoch *a = &t.e[t.ne - 1], *b = &h->e[h->ne - 1];
    printf("end (target | host): lat %.12f | %.12f deg, lon %.12f | %.12f deg, h %.6f | %.6f m\n",
           a->v[0] * 57.29577951308232, b->v[0] * 57.29577951308232, a->v[1] * 57.29577951308232,
           b->v[1] * 57.29577951308232, a->v[2], b->v[2]);
    printf("end v ENU (m/s): %.3e %.3e %.3e | %.3e %.3e %.3e\n", a->v[3], a->v[4], a->v[5],
           b->v[3], b->v[4], b->v[5]);
    printf("end inc, azi, gtf (deg): %.6f %.6f %.6f | %.6f %.6f %.6f\n", a->v[10] * 57.29577951308232,
           a->v[11] * 57.29577951308232, a->v[12] * 57.29577951308232, b->v[10] * 57.29577951308232,
           b->v[11] * 57.29577951308232, b->v[12] * 57.29577951308232);
  }
  return fw_fail;
}

/* the end attitude against the closed-form truth of the log */
static void fw_truth(const fw_out *h)
{
  bn_real C[3][3], q[4];
  double qt[4], qe[4];
  int i;
  const fw_epoch *e;
  if (h->ne != FW_LOG_N / 100) {
    /* NOLINTNEXTLINE(bugprone-integer-division): an epoch every 100 samples, a count */
    fw_check("host output epochs parsed (missing ones)", (double)(FW_LOG_N / 100 - h->ne), 0.0);
    return;
  }
  e = &h->e[h->ne - 1];
  bn_euler_to_dcm((bn_real)FW_LOG_END_PITCH_RAD, (bn_real)FW_LOG_END_ROLL_RAD,
                  (bn_real)FW_LOG_END_AZI_RAD, C);
  bn_dcm_to_q((const bn_real(*)[3])C, q);
  for (i = 0; i < 4; ++i) {
    qt[i] = (double)q[i];
    qe[i] = e->v[6 + i];
  }
  /* The log is error-free: what remains is the filter's own correction on
   * error-free data (its ZARU/ZUPT feedback within the default initial
   * sigmas), measured 4.4e-6 rad in the double build and 4.2e-6 rad in
   * float, so not float rounding; bound 2e-5 rad (4 arcsec), 5x that. */
  fw_check("end attitude vs closed-form truth (rad)", fw_qangle(qt, qe), 2e-5);
  fw_check("end velocity vs truth (at rest: 0) (m/s)",
           sqrt(e->v[3] * e->v[3] + e->v[4] * e->v[4] + e->v[5] * e->v[5]), 1e-3);
}

int main(int argc, char **argv)
{
  static fw_out host;
  fw_io io;
  int fail;
  io.now = NULL;
  io.line = fw_host_line;
  io.ctx = &host;
  printf("fw_host: the firmware example's computation on the host (bn_real %s)\n",
         BN_REAL_IS_FLOAT ? "float" : "double");
  fail = fw_run(&io);
  if (fail) printf("FAIL fw_run reported %d failed internal checks\n", fail);
  if (argc == 2 && strcmp(argv[1], "--truth") == 0) {
    fw_truth(&host);
  } else if (argc == 3 && strcmp(argv[1], "--compare") == 0) {
    fail += fw_compare(&host, argv[2]);
  } else if (argc != 1) {
    fprintf(stderr, "usage: fw_host [--truth | --compare TARGET.txt]\n");
    return 2;
  }
  if (!(argc == 3 && strcmp(argv[1], "--compare") == 0)) fail += fw_fail; /* compare returned it */
  printf("%d failed\n", fail);
  return fail ? 1 : 0;
}

/*
 * consumer: compiled and run by .ci/run against an installed borenav, once
 * through find_package(borenav) and once through pkg-config.  It calls the
 * core and checks two closed forms, so a wrong header, library or real-type
 * definition fails here rather than in a user's build.
 */
#include <math.h>
#include <stdio.h>

#include <borenav/bn_earth.h>
#include <borenav/bn_math.h>

int main(void)
{
  bn_real rv[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.5)}, q[4], C[3][3];
  double g;
  int bad = 0;
  bn_q_from_rotvec(rv, q);
  bn_q_to_dcm(q, C);
  /* a 0.5 rad turn about z: C[1][0] = sin(0.5) */
  if (fabs((double)C[1][0] - sin(0.5)) > 1e-6) bad = 1;
  /* the thesis's normal gravity on the equator is its a1 */
  g = (double)bn_earth_gravity(bn_earth_wgs84(), BN_R(0.0), BN_R(0.0));
  if (fabs(g - 9.7803267715) > 1e-5) bad = 1;
  printf("borenav consumer: bn_real is %s, C[1][0] = %.9f, g(0, 0) = %.7f m/s^2: %s\n",
         BN_REAL_IS_FLOAT ? "float" : "double", (double)C[1][0], g, bad ? "FAIL" : "ok");
  return bad;
}

#ifndef GFX_XMATH_H
#define GFX_XMATH_H
/*
 * xmath: the language's maths in degrees (on the runtime's m3_sin_deg and
 * m3_cos_deg), exact where a student expects it:
 * sin(30) is 0.5, cos(90) is 0, sin(45) == cos(45), so rotate(90) prints a
 * clean matrix. Also the random number generator (xoroshiro128+, seeded by
 * splitmix64), deterministic from its seed.
 */
#include <stdint.h>

double xm_sind(double deg);
double xm_cosd(double deg);
double xm_tand(double deg);

/* Inverse functions in degrees, snapped to an integer when within 1e-10. */
double xm_deg(double radians);

/* Random numbers: state is two words; xm_seed sets them from any seed. */
void xm_seed(uint64_t s[2], uint64_t seed);
uint64_t xm_next(uint64_t s[2]);
double xm_random(uint64_t s[2]); /* [0, 1), 53 bits */

#endif

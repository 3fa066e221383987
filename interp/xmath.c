/* xmath: exact-where-expected degree trigonometry and the PRNG. */
#include "xmath.h"

#include "render3d/m3.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

/* The runtime's exact degree trigonometry (runtime/render3d/m3_math.c), without a
 * negative zero (sin(180) prints as 0). */
double xm_sind(double deg)
{
    return m3_sin_deg(deg) + 0.0;
}

double xm_cosd(double deg)
{
    return m3_cos_deg(deg) + 0.0;
}

double xm_tand(double deg)
{
    double c = xm_cosd(deg);
    return xm_sind(deg) / c;
}

double xm_deg(double radians)
{
    double d = radians * 180 / PI;
    double r = round(d);
    return fabs(d - r) < 1e-10 ? r + 0.0 : d;
}

/* splitmix64: turns any seed into well-mixed state words */
static uint64_t splitmix(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

void xm_seed(uint64_t s[2], uint64_t seed)
{
    s[0] = splitmix(&seed);
    s[1] = splitmix(&seed);
    if (!s[0] && !s[1])
        s[1] = 1;
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

/* xoroshiro128+ (Blackman and Vigna, 2016) */
uint64_t xm_next(uint64_t s[2])
{
    uint64_t s0 = s[0], s1 = s[1];
    uint64_t r = s0 + s1;
    s1 ^= s0;
    s[0] = rotl(s0, 24) ^ s1 ^ (s1 << 16);
    s[1] = rotl(s1, 37);
    return r;
}

double xm_random(uint64_t s[2])
{
    return (double)(xm_next(s) >> 11) * (1.0 / 9007199254740992.0);
}

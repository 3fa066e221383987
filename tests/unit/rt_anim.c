/* Unit tests of runtime/anim: easing values at known t (worked out by hand
 * from the easings.net formulas), tweens, keyframes and arc-length paths. */
#include "anim/anim.h"
#include "check.h"

#include <stdlib.h>

#define EPS 1e-9

static void test_ends(void)
{
    /* every curve is exactly 0 at t=0 and exactly 1 at t=1, clamped outside */
    for (int e = 0; e < AN_EASE_COUNT; e++) {
        CHECK(an_ease((AnEase)e, 0.0) == 0.0);
        CHECK(an_ease((AnEase)e, 1.0) == 1.0);
        CHECK(an_ease((AnEase)e, -3.0) == 0.0);
        CHECK(an_ease((AnEase)e, 7.0) == 1.0);
        CHECK(an_ease((AnEase)e, NAN) == 0.0);
        CHECK(an_ease((AnEase)e, INFINITY) == 1.0);
        double mid = an_ease((AnEase)e, 0.5);
        CHECK(isfinite(mid));
    }
    /* an unknown curve is linear */
    CHECK_NEAR(an_ease((AnEase)999, 0.3), 0.3, EPS);
    CHECK_NEAR(an_ease((AnEase)-1, 0.3), 0.3, EPS);
}

/* Hand-computed values at t = 0.25 and 0.5. */
static void test_polynomials(void)
{
    CHECK_NEAR(an_ease(AN_LINEAR, 0.25), 0.25, EPS);
    CHECK_NEAR(an_ease(AN_QUAD_IN, 0.25), 0.0625, EPS);          /* t^2 */
    CHECK_NEAR(an_ease(AN_QUAD_OUT, 0.25), 0.4375, EPS);         /* 1-(0.75)^2 */
    CHECK_NEAR(an_ease(AN_QUAD_IN_OUT, 0.25), 0.125, EPS);       /* 2t^2 */
    CHECK_NEAR(an_ease(AN_QUAD_IN, 0.5), 0.25, EPS);
    CHECK_NEAR(an_ease(AN_QUAD_OUT, 0.5), 0.75, EPS);
    CHECK_NEAR(an_ease(AN_QUAD_IN_OUT, 0.5), 0.5, EPS);
    CHECK_NEAR(an_ease(AN_CUBIC_IN, 0.25), 0.015625, EPS);
    CHECK_NEAR(an_ease(AN_CUBIC_OUT, 0.25), 0.578125, EPS);      /* 1-0.421875 */
    CHECK_NEAR(an_ease(AN_CUBIC_IN_OUT, 0.25), 0.0625, EPS);     /* 4t^3 */
    CHECK_NEAR(an_ease(AN_CUBIC_IN_OUT, 0.5), 0.5, EPS);
    CHECK_NEAR(an_ease(AN_QUART_IN, 0.25), 0.00390625, EPS);
    CHECK_NEAR(an_ease(AN_QUART_OUT, 0.25), 0.68359375, EPS);    /* 1-0.31640625 */
    CHECK_NEAR(an_ease(AN_QUART_IN_OUT, 0.25), 0.03125, EPS);    /* 8t^4 */
    CHECK_NEAR(an_ease(AN_QUINT_IN, 0.5), 0.03125, EPS);
    CHECK_NEAR(an_ease(AN_QUINT_OUT, 0.5), 0.96875, EPS);
    CHECK_NEAR(an_ease(AN_QUINT_IN_OUT, 0.25), 0.015625, EPS);   /* 16t^5 */
    CHECK_NEAR(an_ease(AN_SMOOTHSTEP, 0.25), 0.15625, EPS);      /* t^2(3-2t) */
}

static void test_transcendental(void)
{
    CHECK_NEAR(an_ease(AN_SINE_IN, 0.25), 0.07612046748871326, EPS);  /* 1-cos(pi/8) */
    CHECK_NEAR(an_ease(AN_SINE_OUT, 0.25), 0.38268343236508978, EPS); /* sin(pi/8) */
    CHECK_NEAR(an_ease(AN_SINE_IN, 0.5), 0.29289321881345248, EPS);   /* 1-sqrt(2)/2 */
    CHECK_NEAR(an_ease(AN_SINE_IN_OUT, 0.5), 0.5, EPS);
    CHECK_NEAR(an_ease(AN_SINE_IN_OUT, 0.25), 0.14644660940672624, EPS);
    CHECK_NEAR(an_ease(AN_EXPO_IN, 0.5), 0.03125, EPS);               /* 2^-5 */
    CHECK_NEAR(an_ease(AN_EXPO_OUT, 0.5), 0.96875, EPS);
    CHECK_NEAR(an_ease(AN_EXPO_IN, 0.25), 0.0055242717280199, EPS);   /* 2^-7.5 */
    CHECK_NEAR(an_ease(AN_EXPO_OUT, 0.25), 0.8232233047033631, EPS);  /* 1-2^-2.5 */
    CHECK_NEAR(an_ease(AN_EXPO_IN_OUT, 0.25), 0.015625, EPS);         /* 2^-5/2 */
    CHECK_NEAR(an_ease(AN_EXPO_IN_OUT, 0.5), 0.5, EPS);
    CHECK_NEAR(an_ease(AN_CIRC_IN, 0.5), 0.1339745962155614, EPS);    /* 1-sqrt(.75) */
    CHECK_NEAR(an_ease(AN_CIRC_OUT, 0.5), 0.8660254037844386, EPS);
    CHECK_NEAR(an_ease(AN_CIRC_IN, 0.25), 0.0317541634481457, EPS);   /* 1-sqrt(.9375) */
    CHECK_NEAR(an_ease(AN_CIRC_OUT, 0.25), 0.6614378277661477, EPS);  /* sqrt(.4375) */
    CHECK_NEAR(an_ease(AN_CIRC_IN_OUT, 0.25), 0.0669872981077807, EPS);
    CHECK_NEAR(an_ease(AN_CIRC_IN_OUT, 0.5), 0.5, EPS);
}

static void test_overshoot(void)
{
    /* back: c1 = 1.70158, c3 = 2.70158, c2 = 2.5949095 */
    CHECK_NEAR(an_ease(AN_BACK_IN, 0.5), 2.70158 / 8 - 1.70158 / 4, EPS); /* -0.0876975 */
    CHECK_NEAR(an_ease(AN_BACK_OUT, 0.5), 1.0876975, EPS);
    CHECK_NEAR(an_ease(AN_BACK_IN, 0.25), -0.0641365625, EPS);
    CHECK_NEAR(an_ease(AN_BACK_OUT, 0.25), 0.8174096875, EPS);
    CHECK_NEAR(an_ease(AN_BACK_IN_OUT, 0.25), -0.09968184375, EPS);
    CHECK_NEAR(an_ease(AN_BACK_IN_OUT, 0.5), 0.5, EPS);
    /* elastic: sin arguments land on 30-degree multiples */
    CHECK_NEAR(an_ease(AN_ELASTIC_OUT, 0.5), 1.015625, EPS);   /* 1 + sin(150deg)/32 */
    CHECK_NEAR(an_ease(AN_ELASTIC_IN, 0.5), -0.015625, EPS);
    CHECK_NEAR(an_ease(AN_ELASTIC_OUT, 0.25), 1.0 - 0.5 * 0.1767766952966369, EPS);
    CHECK_NEAR(an_ease(AN_ELASTIC_IN, 0.25), -0.0055242717280199, EPS);
    CHECK_NEAR(an_ease(AN_ELASTIC_IN_OUT, 0.25), 0.03125 * 0.766044443118978 / 2, EPS);
    CHECK_NEAR(an_ease(AN_ELASTIC_IN_OUT, 0.5), 0.5, EPS);
    /* bounce: n1 = 7.5625, d1 = 2.75 */
    CHECK_NEAR(an_ease(AN_BOUNCE_OUT, 0.25), 0.47265625, EPS);
    CHECK_NEAR(an_ease(AN_BOUNCE_OUT, 0.5), 0.765625, EPS);
    CHECK_NEAR(an_ease(AN_BOUNCE_IN, 0.5), 0.234375, EPS);
    CHECK_NEAR(an_ease(AN_BOUNCE_IN, 0.25), 0.02734375, EPS);
    CHECK_NEAR(an_ease(AN_BOUNCE_IN_OUT, 0.25), 0.1171875, EPS);
    CHECK_NEAR(an_ease(AN_BOUNCE_IN_OUT, 0.5), 0.5, EPS);
}

static void test_css(void)
{
    /* at curve parameter u = 1/2: ease x = 0.3125, y = 0.5375; ease-in x = 0.6575, y = 0.5 */
    CHECK_NEAR(an_ease(AN_CSS_EASE, 0.3125), 0.5375, 1e-9);
    CHECK_NEAR(an_ease(AN_CSS_EASE_IN, 0.6575), 0.5, 1e-9);
    CHECK_NEAR(an_ease(AN_CSS_EASE_OUT, 1 - 0.6575), 0.5, 1e-9);
    CHECK_NEAR(an_ease(AN_CSS_EASE_IN_OUT, 0.5), 0.5, 1e-9);
    for (int i = 1; i < 10; i++) {
        double t = i / 10.0;
        /* point symmetry: ease-in and ease-out mirror each other; ease-in-out is odd */
        CHECK_NEAR(an_ease(AN_CSS_EASE_IN, t) + an_ease(AN_CSS_EASE_OUT, 1 - t), 1.0, 1e-9);
        CHECK_NEAR(an_ease(AN_CSS_EASE_IN_OUT, t) + an_ease(AN_CSS_EASE_IN_OUT, 1 - t), 1.0, 1e-9);
    }
    /* linear control points give the identity */
    CHECK_NEAR(an_cubic_bezier(1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3, 0.37), 0.37, 1e-9);
}

static void test_names(RsCtx *ctx)
{
    AnEase e;
    for (int i = 0; i < AN_EASE_COUNT; i++) {
        CHECK_INT(an_ease_parse(ctx, an_ease_name((AnEase)i), &e), RS_OK);
        CHECK_INT(e, i);
    }
    const char *same[] = {"quad-in-out", "QuadInOut", "easeInOutQuad", "in-out-quad",
                          "inOutQuad", "quad_in_out", "QUAD IN OUT"};
    for (size_t i = 0; i < sizeof same / sizeof *same; i++) {
        e = AN_LINEAR;
        CHECK_INT(an_ease_parse(ctx, same[i], &e), RS_OK);
        CHECK_INT(e, AN_QUAD_IN_OUT);
    }
    CHECK_INT(an_ease_parse(ctx, "ease-in-out", &e), RS_OK);
    CHECK_INT(e, AN_CSS_EASE_IN_OUT);
    CHECK_INT(an_ease_parse(ctx, "easeOutBounce", &e), RS_OK);
    CHECK_INT(e, AN_BOUNCE_OUT);
    CHECK_INT(an_ease_parse(ctx, "in", &e), RS_OK);
    CHECK_INT(e, AN_CUBIC_IN);
    CHECK_STR(an_ease_name(AN_ELASTIC_IN_OUT), "elastic-in-out");
    CHECK_STR(an_ease_name((AnEase)500), "linear");
    CHECK_INT(an_ease_parse(ctx, "wobble", &e), RS_ERR);
    CHECK(strncmp(ctx->err, "unknown easing 'wobble' (use linear, ease,", 42) == 0);
    CHECK_INT(an_ease_parse(ctx, "quad-sideways", &e), RS_ERR);
    CHECK_INT(an_ease_parse(ctx, "", &e), RS_ERR);
    CHECK_INT(an_ease_parse(ctx, NULL, &e), RS_ERR);
    CHECK_INT(an_ease_parse(ctx, "an-easing-name-far-too-long-to-be-real-at-all", &e), RS_ERR);
}

static void test_tweens(void)
{
    CHECK_NEAR(an_tween(10, 20, 0.5, AN_LINEAR), 15, EPS);
    CHECK_NEAR(an_tween(10, 20, 0.5, AN_QUAD_IN), 12.5, EPS);
    CHECK(an_tween(0.1, 0.7, 1.0, AN_SINE_OUT) == 0.7); /* exact end */
    CHECK(an_tween(0.1, 0.7, 0.0, AN_SINE_OUT) == 0.1);
    CHECK(an_tween(0.1, 0.7, 5.0, AN_BACK_IN) == 0.7);
    double a[3] = {0, 10, 100}, b[3] = {10, 30, 0}, o[3];
    an_tween_v(a, b, 3, 0.25, AN_LINEAR, o);
    CHECK_NEAR(o[0], 2.5, EPS);
    CHECK_NEAR(o[1], 15, EPS);
    CHECK_NEAR(o[2], 75, EPS);
    an_tween_v(a, b, 3, 0.5, AN_LINEAR, a); /* out aliases a */
    CHECK_NEAR(a[2], 50, EPS);
    uint8_t black[4] = {0, 0, 0, 255}, white[4] = {255, 255, 255, 0}, c[4];
    an_tween_rgba(black, white, 0.5, AN_LINEAR, c); /* 127.5 rounds up */
    CHECK_INT(c[0], 128);
    CHECK_INT(c[3], 128);
    an_tween_rgba(black, white, 0.5, AN_BACK_OUT, c); /* 255 * 1.0877 saturates */
    CHECK_INT(c[0], 255);
    CHECK_INT(c[3], 0);
    an_tween_rgba(black, white, 0.5, AN_BACK_IN, c); /* below 0 saturates */
    CHECK_INT(c[0], 0);
    CHECK_INT(c[3], 255);
}

static void test_keys(RsCtx *ctx)
{
    double t3[3] = {0, 0.5, 1}, v3[3] = {0, 10, 0};
    CHECK_INT(an_keys_check(ctx, t3, 3), RS_OK);
    CHECK_NEAR(an_keys(t3, v3, NULL, 3, 0.25), 5, EPS);
    CHECK_NEAR(an_keys(t3, v3, NULL, 3, 0.75), 5, EPS);
    CHECK_NEAR(an_keys(t3, v3, NULL, 3, 0.5), 10, EPS);
    CHECK(an_keys(t3, v3, NULL, 3, -1) == 0);   /* clamped before */
    CHECK(an_keys(t3, v3, NULL, 3, 2) == 0);    /* clamped after */
    CHECK(an_keys(t3, v3, NULL, 3, NAN) == 0);
    AnEase ez[2] = {AN_QUAD_IN, AN_LINEAR};
    CHECK_NEAR(an_keys(t3, v3, ez, 3, 0.25), 2.5, EPS); /* 10 * 0.5^2 */
    CHECK_NEAR(an_keys(t3, v3, ez, 3, 0.75), 5, EPS);
    /* two keys at t=0.5 make a jump from 10 to 20 */
    double t4[4] = {0, 0.5, 0.5, 1}, v4[4] = {0, 10, 20, 30};
    CHECK_INT(an_keys_check(ctx, t4, 4), RS_OK);
    CHECK_NEAR(an_keys(t4, v4, NULL, 4, 0.5), 20, EPS);
    CHECK_NEAR(an_keys(t4, v4, NULL, 4, 0.25), 5, EPS);
    CHECK_NEAR(an_keys(t4, v4, NULL, 4, 0.75), 25, EPS);
    /* one key: constant */
    double t1 = 3, v1 = 42;
    CHECK(an_keys(&t1, &v1, NULL, 1, -5) == 42 && an_keys(&t1, &v1, NULL, 1, 50) == 42);
    /* points (dim 2) */
    double tp[2] = {1, 3}, vp[4] = {0, 0, 10, 20}, o[2];
    an_keys_v(tp, vp, NULL, 2, 2, 2.0, o);
    CHECK_NEAR(o[0], 5, EPS);
    CHECK_NEAR(o[1], 10, EPS);
    an_keys_v(tp, vp, NULL, 2, 2, 0.0, o);
    CHECK(o[0] == 0 && o[1] == 0);
    /* bad tables */
    double bad[3] = {0, 0.5, 0.2};
    CHECK_INT(an_keys_check(ctx, bad, 3), RS_ERR);
    CHECK_STR(ctx->err, "keyframe 3 (t=0.2) comes before keyframe 2 (t=0.5)");
    double nan2[2] = {0, NAN};
    CHECK_INT(an_keys_check(ctx, nan2, 2), RS_ERR);
    CHECK_STR(ctx->err, "keyframe 2 has a time that is not a finite number");
    CHECK_INT(an_keys_check(ctx, t3, 0), RS_ERR);
    CHECK_STR(ctx->err, "keyframes need at least one key");
}

static void test_polyline(RsCtx *ctx)
{
    double sq[10] = {0, 0, 10, 0, 10, 10, 0, 10, 0, 0};
    AnPath *p = an_path_new(ctx, AN_PATH_POLYLINE, sq, 5);
    CHECK(p != NULL);
    AnPathPoint q;
    CHECK_NEAR(an_path_length(p), 40, EPS);
    an_path_at(p, 0.5, &q); /* halfway round a square: the opposite corner */
    CHECK(q.x == 10 && q.y == 10);
    CHECK_NEAR(q.angle, 180, EPS); /* leaving it towards -x */
    an_path_at(p, 0.125, &q);
    CHECK(q.x == 5 && q.y == 0);
    CHECK(q.angle == 0 && q.tx == 1 && q.ty == 0);
    an_path_at(p, 0.25, &q); /* a corner: the direction of the next side (down on screen) */
    CHECK(q.x == 10 && q.y == 0);
    CHECK_NEAR(q.angle, -90, EPS);
    an_path_at(p, 1.0, &q); /* the end, arriving upwards */
    CHECK(q.x == 0 && q.y == 0);
    CHECK_NEAR(q.angle, 90, EPS);
    an_path_at(p, NAN, &q);
    CHECK(q.x == 0 && q.y == 0);
    an_path_free(ctx, p);
    /* unequal sides: t measures length, not point count */
    double un[8] = {0, 0, 1, 0, 1, 0, 11, 0}; /* with a repeated point */
    p = an_path_new(ctx, AN_PATH_POLYLINE, un, 4);
    an_path_at(p, 0.5, &q);
    CHECK_NEAR(q.x, 5.5, EPS);
    an_path_at(p, 1.0 / 11, &q); /* exactly at the repeated point */
    CHECK_NEAR(q.x, 1, EPS);
    CHECK(q.angle == 0);
    an_path_free(ctx, p);
    /* one point: length 0, stays put */
    double one[2] = {3, 4};
    p = an_path_new(ctx, AN_PATH_POLYLINE, one, 1);
    an_path_at(p, 0.7, &q);
    CHECK(q.x == 3 && q.y == 4 && q.angle == 0 && q.tx == 1);
    an_path_free(ctx, p);
}

static void test_bezier(RsCtx *ctx)
{
    /* quarter circle of radius 100 about (0,0): k = 4/3 (sqrt 2 - 1) */
    const double k = 0.5522847498307936 * 100;
    double qc[8] = {100, 0, 100, k, k, 100, 0, 100};
    AnPath *p = an_path_new(ctx, AN_PATH_BEZIER, qc, 4);
    CHECK(p != NULL);
    CHECK_NEAR(an_path_length(p), 50 * 3.14159265358979, 0.05);
    AnPathPoint q, prev;
    an_path_at(p, 0, &prev);
    CHECK_NEAR(prev.angle, -90, 1e-6); /* starts heading down the screen */
    for (int i = 1; i <= 8; i++) {
        an_path_at(p, i / 8.0, &q);
        /* on the circle, at equal angles (arc-length uniform) */
        CHECK_NEAR(hypot(q.x, q.y), 100, 0.03);
        CHECK_NEAR(atan2(q.y, q.x) * 180 / 3.14159265358979, 90.0 * i / 8, 0.05);
        CHECK_NEAR(hypot(q.x - prev.x, q.y - prev.y), 2 * 100 * sin(3.14159265358979 / 32), 0.01);
        prev = q;
    }
    CHECK(q.x == 0 && q.y == 100);
    CHECK_NEAR(q.angle, 180, 1e-6);
    an_path_free(ctx, p);
    /* a straight Bezier with bunched control points still moves uniformly */
    double st[8] = {0, 0, 1, 0, 2, 0, 30, 0};
    p = an_path_new(ctx, AN_PATH_BEZIER, st, 4);
    an_path_at(p, 0.5, &q);
    CHECK_NEAR(q.x, 15, 0.01);
    an_path_free(ctx, p);
    /* coincident control points: the tangent falls back to the chord */
    double cusp[14] = {0, 0, 0, 0, 10, 10, 10, 10, 10, 10, 20, 0, 20, 0};
    p = an_path_new(ctx, AN_PATH_BEZIER, cusp, 7);
    CHECK(p != NULL);
    an_path_at(p, 0, &q);
    CHECK_NEAR(q.angle, -45, 0.5);
    an_path_at(p, 1, &q);
    CHECK_NEAR(q.angle, 45, 0.5);
    an_path_free(ctx, p);
    /* all points equal */
    double same[8] = {5, 5, 5, 5, 5, 5, 5, 5};
    p = an_path_new(ctx, AN_PATH_BEZIER, same, 4);
    an_path_at(p, 0.5, &q);
    CHECK(q.x == 5 && q.y == 5 && q.angle == 0);
    an_path_free(ctx, p);
}

static void test_path_errors(RsCtx *ctx)
{
    double xy[10] = {0, 0, 1, 1, 2, 2, 3, 3, 4, 4};
    CHECK(an_path_new(ctx, AN_PATH_BEZIER, xy, 5) == NULL);
    CHECK_STR(ctx->err, "a Bezier path needs 3k+1 points (4, 7, 10, ...), got 5");
    CHECK(an_path_new(ctx, AN_PATH_BEZIER, xy, 1) == NULL);
    CHECK(an_path_new(ctx, AN_PATH_POLYLINE, xy, 0) == NULL);
    CHECK_STR(ctx->err, "a path needs at least one point");
    xy[5] = NAN;
    CHECK(an_path_new(ctx, AN_PATH_POLYLINE, xy, 5) == NULL);
    CHECK_STR(ctx->err, "path point 3 is not finite");
    CHECK(an_path_new(ctx, (AnPathKind)7, xy, 5) == NULL);
    CHECK(an_path_new(ctx, AN_PATH_POLYLINE, xy, AN_PATH_MAX_POINTS + 1) == NULL);
    an_path_free(ctx, NULL);
}


static int stop_at_once(void *ud, uint64_t work)
{
    (void)ud;
    (void)work;
    return 1;
}

static void test_limits(void)
{
    double xy[8] = {0, 0, 1, 2, 3, 4, 5, 6};
    for (int n = 0; n < 5; n++) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        ctx.alloc = failing_alloc;
        alloc_budget = n;
        AnPath *p = an_path_new(&ctx, AN_PATH_BEZIER, xy, 4);
        if (n < 3) {
            CHECK(p == NULL);
            CHECK_STR(ctx.err, "out of memory");
        } else {
            CHECK(p != NULL);
        }
        an_path_free(&ctx, p);
    }
    /* a long path building its table is stopped by the work hook */
    size_t n = 3 * 4000 + 1;
    double *big = calloc(2 * n, sizeof *big);
    for (size_t i = 0; i < 2 * n; i++)
        big[i] = (double)(i % 17);
    RsCtx ctx;
    rs_ctx_init(&ctx);
    ctx.tick = stop_at_once;
    CHECK(an_path_new(&ctx, AN_PATH_BEZIER, big, n) == NULL);
    CHECK_STR(ctx.err, "stopped");
    free(big);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_ends();
    test_polynomials();
    test_transcendental();
    test_overshoot();
    test_css();
    test_names(&ctx);
    test_tweens();
    test_keys(&ctx);
    test_polyline(&ctx);
    test_bezier(&ctx);
    test_path_errors(&ctx);
    test_limits();
    return check_done("rt_anim");
}

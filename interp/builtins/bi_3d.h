#ifndef GFX_BI_3D_H
#define GFX_BI_3D_H
/*
 * bi_3d: what the 3D domain's files share (bi_3d.c: solids, camera,
 * render; bi_3d_draw.c: lines, points, axes and projected points).
 *
 * State: I->d3 (a Bi3D, created on first use, freed by bi_3d_free) owns the
 * M3Scene, which owns its solids and one reference to each solid's mesh.
 */
#include "builtins.h"
#include "render3d/m3.h"

/* The 3D domain's state. */
typedef struct Bi3D {
    M3Scene *sc;       /* solids, camera, projection, viewport, last stats and depth */
    M3Shading shading; /* shading() setting: flat (default) or none */
    bool rendered;     /* render() ran at least once (stats are meaningful) */
    char method[40];   /* method name of the last render, as given */
    int rx, ry, rw, rh;  /* the last render's viewport in canvas pixels */
    M3Projection rproj;  /* the last render's projection (to read its depth buffer) */
    int unrendered;      /* solids added since the last render */
    const Ast *last_add; /* the call that added the last of them, and its source */
    const struct Source *last_src;
} Bi3D;

/* The domain state, created with the default camera on first use. */
Bi3D *bi_3d_state(Interp *I);

/* Raise the runtime's failure (I->rs.err) as an error of the current builtin. */
_Noreturn void bi_3d_fail(Interp *I, int rc);

/* The current viewport in canvas pixels (the whole canvas when none). */
void bi_3d_viewport(Interp *I, const M3Scene *sc, int *x, int *y, int *w, int *h);

/* Argument i (a point3 in the signature) with finite coordinates. */
M3Vec3 bi_3d_point(Interp *I, BiArgs *a, int i);

/* The current 3D model transform, checked (finite; no 2D transform in effect). */
M3Mat4 bi_3d_model(Interp *I);

#endif

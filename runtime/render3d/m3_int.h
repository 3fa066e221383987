#ifndef GFX_M3_INT_H
#define GFX_M3_INT_H
/*
 * m3_int: what the m3_*.c files share and nobody else sees — mesh
 * allocation, and the render pipeline's polygon list that the hidden-surface
 * methods (m3_zbuf.c, m3_scan.c, m3_paint.c, m3_bsp.c) consume.
 *
 * Screen space: x right, y down, in units of 1/256 pixel (M3_SUB); pixel
 * (px, py) has its centre at ((px << 8) + 128, (py << 8) + 128). Depth is the
 * window depth (z_ndc + 1) / 2: 0 at the near plane, 1 at the far plane.
 * Every method decides coverage with the same rule (top-left: a pixel centre
 * on a left or top edge is inside, on a right or bottom edge outside) by the
 * same exact integer edge walk (M3Edge), and the same depth (m3_depth_at), so
 * their images can be compared pixel for pixel.
 */
#include "m3.h"

#include <math.h>

/* {====== Meshes ======} */

/* A mesh with room for nv vertices, nf faces and ni indices (fstart[nf] =
 * ni is set; everything else zero). NULL on out of memory. */
M3Mesh *m3_mesh_alloc(RsCtx *ctx, int nv, int nf, size_t ni);
/* Compute fn and vn from the positions and faces. */
void m3_mesh_finish(M3Mesh *m);
/* Newell's normal of face f (not normalized: its length is twice the area). */
M3Vec3 m3_newell(const M3Vec3 *v, const int *idx, int n);

/* {====== Screen polygons ======} */

#define M3_SUB 256 /* sub-pixel steps per pixel (8 fractional bits) */

/* A polygon vertex in screen space. */
typedef struct M3SVert {
    int32_t x, y; /* position in 1/256 pixel */
    double z;     /* window depth */
    uint8_t edge; /* 1 if the edge from this vertex to the next is a mesh edge */
} M3SVert;

enum {
    M3P_FILL = 1,   /* fill the polygon */
    M3P_EDGES = 2,  /* draw its mesh edges */
    M3P_PLANE = 4,  /* the depth plane is valid (nonzero screen area) */
    M3P_CONVEX = 8  /* convex in screen space (fan-triangulable) */
};

/* A clipped, projected face ready for a hidden-surface method. Its index in
 * the list is its submission order (ties go to the lower index). */
typedef struct M3Poly {
    int first, n;          /* vertices sv[first .. first+n-1] */
    double za, zb, zc;     /* depth plane z = za*x + zb*y + zc, x and y in pixels */
    double zmin, zmax;     /* depth range of its vertices */
    int32_t x0, y0, x1, y1; /* bounding box in 1/256 pixel */
    uint8_t flags;         /* M3P_* */
    RsPaint paint;         /* shaded fill colour (opaque COPY) */
    RsPaint edge;          /* edge colour */
} M3Poly;

/* An exact edge walker: for each pixel row y it gives the first pixel column
 * whose centre is at or right of the edge, i.e. ceil((X(yc) - 128) / 256)
 * for the edge's X at row centre yc, as a quotient q and remainder rem of an
 * integer division stepped per row (a DDA with no rounding error). */
typedef struct M3Edge {
    int64_t q, rem;  /* crossing = q + (rem > 0) */
    int64_t den;     /* 256 * dy > 0 */
    int64_t sq, sr;  /* per-row step of q and rem (0 <= sr < den) */
    int y_end;       /* first row past the edge */
} M3Edge;

/* floor(a / b) for b > 0. */
static inline int64_t m3_floordiv(int64_t a, int64_t b)
{
    int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

/* First pixel row whose centre is at or below sub-pixel y. */
static inline int m3_row_of(int32_t y)
{
    return (int)m3_floordiv((int64_t)y - 128 + 255, 256);
}

/* Start walking the edge from top (xt, yt) to bottom (xb, yb), yt < yb, at
 * row `row` (between the edge's first row and y_end). */
static inline void m3_edge_init(M3Edge *e, int32_t xt, int32_t yt, int32_t xb, int32_t yb, int row)
{
    int64_t dx = (int64_t)xb - xt, dy = (int64_t)yb - yt;
    /* X(yc) - 128 - 256 p <= 0  <=>  p >= num / den with yc = 256 row + 128 */
    int64_t num = (int64_t)xt * dy + ((int64_t)row * 256 + 128 - yt) * dx - 128 * dy;
    e->den = 256 * dy;
    e->q = m3_floordiv(num, e->den);
    e->rem = num - e->q * e->den;
    e->sq = m3_floordiv(256 * dx, e->den);
    e->sr = 256 * dx - e->sq * e->den;
    e->y_end = m3_row_of(yb);
}

static inline int m3_edge_x(const M3Edge *e)
{
    return (int)(e->q + (e->rem > 0));
}

static inline void m3_edge_step(M3Edge *e)
{
    e->q += e->sq;
    e->rem += e->sr;
    if (e->rem >= e->den) {
        e->q++;
        e->rem -= e->den;
    }
}

/* The depth plane at the centre of row y, and at pixel x of that row. Every
 * method evaluates depth with exactly these two expressions. */
static inline double m3_zrow(const M3Poly *p, int y)
{
    return p->zb * ((double)y + 0.5) + p->zc;
}

static inline float m3_depth_at(const M3Poly *p, double zrow, int x)
{
    return (float)(zrow + p->za * ((double)x + 0.5));
}

/* {====== Render state ======} */

/* What happens to a polygon as soon as it is projected. */
typedef enum M3Stream {
    M3_COLLECT = 0, /* keep it in the list for the method (scanline, painter) */
    M3_ZTEST = 1,   /* fill it now with the depth test (z-buffer); keep it only for its edges */
    M3_PAINT = 2    /* paint it now with its edges, no depth (none, bsp) */
} M3Stream;

/* A face in world space, as the BSP method takes it. */
typedef struct M3WPoly {
    int first, n;     /* vertices in the world pool */
    uint8_t flags;    /* M3P_FILL / M3P_EDGES */
    RsPaint paint;    /* shaded colour */
    RsPaint edge;     /* edge colour */
} M3WPoly;

typedef struct M3WList {
    M3WPoly *p;       /* faces */
    int np, capp;
    M3Vec3 *v;        /* vertex pool */
    uint8_t *e;       /* edge flag per pool vertex */
    size_t nv, capv;
} M3WList;

typedef struct M3R {
    RsCtx *ctx;
    M3Stream stream;        /* what add does with each polygon */
    M3Stats *st;            /* counts (the scene's) */
    RsCanvas *cv;           /* target */
    int rx0, ry0, rx1, ry1; /* raster rectangle in pixels, inclusive; empty if rx0 > rx1 */
    float *depth;           /* depth buffer / image, canvas-sized */
    size_t dstride;         /* floats per depth row */
    M3Poly *polys;          /* the polygon list */
    int np, capp;
    M3SVert *sv;            /* vertex pool of the polygons */
    size_t nsv, capsv;
    int *xs;                /* scratch crossings for m3_fill_polygon, capacity maxn */
    int maxn;               /* largest polygon in the list */
    M3Vec4 *cva, *cvb;      /* clipping scratch: two vertex buffers ... */
    uint8_t *cea, *ceb;     /* ... and their edge flags, ccap entries each */
    int ccap;
    uint64_t ticked;        /* work already reported to rs_tick (see m3_tick) */
    M3WList *world;         /* the faces in world space, for a method that takes them; or NULL */
    M3Vec4 cop;             /* world-space centre of projection (w 0: a direction) */
    M3Mat4 pv;              /* projection * view */
    double vx, vy, vw, vh;  /* viewport */
} M3R;

/* The files of the pipeline call each other in one direction only:
 * m3_pipe (front end, method table) -> the methods (m3_zbuf, m3_scan,
 * m3_paint, m3_bsp) -> m3_clip (the polygon list) -> m3_raster (pixels). */

/* {====== m3_raster.c: pixels ======} */

/* Write pixels [x0, x1) of row y with p's colour, clipped to the raster
 * rectangle: with ztest, only where p's depth is nearer than the buffer
 * (and update it); without, always (the depth image records p's depth). */
void m3_span(M3R *r, const M3Poly *p, int y, int x0, int x1, bool ztest);
/* Fill polygon p (any shape: triangles and convex polygons by fans of
 * triangles, others by the even-odd rule) through m3_span. */
void m3_fill_polygon(M3R *r, const M3Poly *p, bool ztest);
/* Draw p's mesh edges (1-pixel lines); with ztest only where the line is
 * not behind the depth buffer (a bias of the face's depth slope). */
void m3_draw_edges(M3R *r, const M3Poly *p, bool ztest);
/* Paint polygons in list order without depth (none, painter and bsp
 * output): fill, then edges, polygon by polygon. RS_STOP if asked. */
int m3_paint_in_order(M3R *r, const int *order, int n);
/* Report the work done since the last call to rs_tick: the sum of the
 * stats counters (faces, pixels, depth tests, sort tests, ...), so a stop
 * request is seen after a bounded amount of real work. RS_STOP if asked. */
int m3_tick(M3R *r);

/* {====== m3_clip.c: the polygon list ======} */

/* The view-volume planes clip-space vertex v is outside (bit k: plane k). */
uint8_t m3_outcode(const M3Vec4 *v);
/* A clip-space vertex (w > 0) in the viewport, in 1/256 pixel. */
M3SVert m3_project(const M3R *r, const M3Vec4 *v, uint8_t edge);
/* Reserve room for m more polygons with nv more vertices in the list. */
int m3_reserve(M3R *r, size_t m, size_t nv);
/* Append the polygon whose n vertices were just written at r->sv + r->nsv
 * (room reserved), then act on it as r->stream says. */
int m3_commit(M3R *r, int n, uint8_t flags, const RsPaint *paint, const RsPaint *edgepaint);
/* Clip a face given in clip space (n vertices, edge flags per vertex) against
 * the view volume, project it and append it to the list. */
int m3_emit(M3R *r, const M3Vec4 *clip, const uint8_t *edge, int n, uint8_t flags,
            const RsPaint *paint, const RsPaint *edgepaint);

/* {====== The hidden-surface methods ======} */

/* Each runs over r's polygon list once every face is in (the z-buffer has
 * filled its polygons as they came; it draws the edges). */
int m3_zbuffer(M3R *r);
int m3_scanline(M3R *r);
int m3_painter(M3R *r);

/* Append a world face (copies the vertices and flags). */
int m3_wlist_add(RsCtx *ctx, M3WList *l, const M3Vec3 *v, const uint8_t *e, int n,
                 uint8_t flags, const RsPaint *paint, const RsPaint *edgepaint);
void m3_wlist_free(RsCtx *ctx, M3WList *l);
/* Build a BSP tree of the faces in r->world, walk it back to front as seen
 * from r->cop, emit the faces in that order and paint them. */
int m3_bsp(M3R *r);

#endif

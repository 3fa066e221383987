#ifndef GFX_M3_H
#define GFX_M3_H
/*
 * m3: 3D for the lab — vectors and 4x4 transforms, polygon meshes (solids,
 * mesh from lists, Wavefront OBJ), a scene with a camera and a projection,
 * and a renderer with several hidden-surface methods drawing into an
 * RsCanvas.
 *
 * Conventions (docs/render3d.md has the full story):
 *   - right-handed coordinates, y up; angles in degrees;
 *   - column vectors: a point p is transformed as M * p, so a * b applies b
 *     first, then a (textbook matrices, as in OpenGL);
 *   - M3Mat4 stores rows: m[r][c] is row r, column c; the translation of an
 *     affine transform is in m[0][3], m[1][3], m[2][3];
 *   - solids are centred at the origin; cylinders, cones, pyramids, prisms
 *     and the torus have the y axis as axis; faces wind counter-clockwise seen
 *     from outside, so the Newell normal points outward;
 *   - the camera looks from `eye` towards `at`; in eye space it sits at the
 *     origin looking down -z with +y up (gluLookAt).
 *
 * Module files: m3_math.c (vectors, matrices, projections), m3_mesh.c
 * (meshes, generators), m3_obj.c (OBJ), m3_scene.c (scene, camera, depth
 * image), m3_pipe.c (the render pipeline: transform, cull, shade, clip,
 * project), m3_raster.c (scan conversion and lines shared by all methods),
 * m3_zbuf.c, m3_scan.c, m3_paint.c, m3_bsp.c (one hidden-surface method
 * each). m3_int.h is private to those files; docs/render3d.md explains it
 * all.
 *
 * Ownership: an M3Mesh is reference counted — every creator returns it with
 * one reference; m3_mesh_ref adds one, m3_mesh_free drops one and frees the
 * mesh at zero. An M3Scene owns its solids, their per-face colours, one
 * reference to each solid's mesh, and the depth buffer of its last render;
 * m3_scene_free releases all of it. Everything is allocated through the
 * RsCtx passed in; use the same ctx to free.
 */
#include "core/canvas.h"
#include "core/rs.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* {====== Vectors and matrices ======} */

typedef struct M3Vec3 {
    double x, y, z;
} M3Vec3;

/* Homogeneous point or direction (w = 0). */
typedef struct M3Vec4 {
    double x, y, z, w;
} M3Vec4;

/* A 4x4 transform, row-major storage, column-vector convention (p' = M p). */
typedef struct M3Mat4 {
    double m[4][4]; /* m[row][column] */
} M3Mat4;

M3Vec3 m3_vec3(double x, double y, double z);
M3Vec3 m3_add(M3Vec3 a, M3Vec3 b);
M3Vec3 m3_sub(M3Vec3 a, M3Vec3 b);
M3Vec3 m3_mulv(M3Vec3 a, double s);          /* a scaled by s */
double m3_dot(M3Vec3 a, M3Vec3 b);
M3Vec3 m3_cross(M3Vec3 a, M3Vec3 b);
double m3_length(M3Vec3 a);
M3Vec3 m3_normalize(M3Vec3 a);               /* (0,0,0) stays (0,0,0) */
bool m3_vec3_finite(M3Vec3 a);               /* no NaN or infinity */

/* sin and cos of an angle in degrees, exact at multiples of 30 and 45
 * degrees where the value is exact or a correctly rounded sqrt: cos(90) ==
 * 0.0, sin(30) == 0.5, sin(-180) == 0.0, cos(60) == 0.5, sin(45) == sqrt(0.5). */
double m3_sin_deg(double deg);
double m3_cos_deg(double deg);

M3Mat4 m3_identity(void);
M3Mat4 m3_translate(double dx, double dy, double dz);
M3Mat4 m3_scale(double sx, double sy, double sz);
/* Scale about the fixed point c: T(c) * S * T(-c). */
M3Mat4 m3_scale_about(double sx, double sy, double sz, M3Vec3 c);
/* Right-handed rotations (counter-clockwise looking from +axis to origin):
 * rotate_z(90) maps (1,0,0) to (0,1,0) exactly. */
M3Mat4 m3_rotate_x(double deg);
M3Mat4 m3_rotate_y(double deg);
M3Mat4 m3_rotate_z(double deg);
/* Rotation by deg about the axis through `through` with direction `axis`
 * (Rodrigues' formula, right-handed about axis). RS_ERR if axis is zero or
 * not finite ("rotate: the axis must be a nonzero vector"). */
int m3_rotate_axis(RsCtx *ctx, M3Mat4 *out, double deg, M3Vec3 axis, M3Vec3 through);

/* Coordinate planes for reflections. */
typedef enum M3Plane {
    M3_PLANE_XY = 0, /* z -> -z */
    M3_PLANE_YZ = 1, /* x -> -x */
    M3_PLANE_ZX = 2  /* y -> -y */
} M3Plane;
M3Mat4 m3_reflect(M3Plane plane);

/* Shears: the first letter names the coordinate that changes, the second the
 * coordinate it changes in proportion to; M3_SHEAR_XY: x' = x + k*y. */
typedef enum M3Shear {
    M3_SHEAR_XY = 0, M3_SHEAR_XZ, M3_SHEAR_YX, M3_SHEAR_YZ, M3_SHEAR_ZX, M3_SHEAR_ZY
} M3Shear;
M3Mat4 m3_shear(M3Shear which, double k);

/* a * b (apply b first). */
M3Mat4 m3_mul(const M3Mat4 *a, const M3Mat4 *b);
/* Determinant. */
double m3_det(const M3Mat4 *m);
/* Inverse by Gauss-Jordan elimination with partial pivoting. RS_ERR "matrix
 * is singular" when a pivot is below 1e-12 times the largest entry (or the
 * matrix is not finite). */
int m3_inverse(RsCtx *ctx, const M3Mat4 *m, M3Mat4 *out);
bool m3_mat_finite(const M3Mat4 *m);

/* M * (p, 1), divided by w when w is neither 0 nor 1. */
M3Vec3 m3_apply_point(const M3Mat4 *m, M3Vec3 p);
/* M * (v, 0): directions (translation ignored). */
M3Vec3 m3_apply_dir(const M3Mat4 *m, M3Vec3 v);
/* A surface normal through M: the inverse transpose of the upper 3x3 (by
 * cofactors, with the sign of the determinant so outward stays outward),
 * normalized. Zero if the 3x3 part is singular. */
M3Vec3 m3_apply_normal(const M3Mat4 *m, M3Vec3 n);
M3Vec4 m3_apply4(const M3Mat4 *m, M3Vec4 v);

/* Print m as four lines "[  1  0  0  0 ]" with %g numbers in aligned
 * columns (-0 shown as 0) into buf (always NUL-terminated). Returns the
 * length the full text needs, like snprintf. */
int m3_mat_format(const M3Mat4 *m, char *buf, size_t n);

/* View matrix (gluLookAt). RS_ERR if eye == at ("camera: eye and target are
 * the same point"), up is zero or parallel to the viewing direction, or any
 * input is not finite. */
int m3_look_at(RsCtx *ctx, M3Vec3 eye, M3Vec3 at, M3Vec3 up, M3Mat4 *out);
/* gluPerspective with fov the vertical angle in degrees. Arguments are not
 * checked here (m3_scene_perspective checks them). */
M3Mat4 m3_perspective(double fov, double aspect, double near, double far);
/* glOrtho. */
M3Mat4 m3_ortho(double l, double r, double b, double t, double near, double far);

/* {====== Meshes ======} */

/* The largest face count any creator accepts (a caller may ask for less). */
#define M3_MAX_FACES 4000000
/* Segments and rings of the generators: 3..M3_MAX_SEGMENTS (rings >= 2). */
#define M3_MAX_SEGMENTS 65536

typedef struct M3Mesh {
    int refs;        /* references held (creators return 1) */
    int nverts;      /* number of vertices, >= 1 */
    M3Vec3 *v;       /* vertex positions (owned) */
    int nfaces;      /* number of faces, >= 1 */
    int *fstart;     /* face f uses fidx[fstart[f] .. fstart[f+1]-1] (owned, nfaces+1) */
    int *fidx;       /* vertex indices, counter-clockwise seen from outside (owned) */
    M3Vec3 *fn;      /* unit face normals by Newell's method, 0 for zero-area faces (owned) */
    M3Vec3 *vn;      /* unit vertex normals: area-weighted face normals (owned) */
    M3Vec3 *cn;      /* per-corner normals from an OBJ's vn (indexed like fidx), or NULL */
} M3Mesh;

/* Add a reference; returns m. */
M3Mesh *m3_mesh_ref(M3Mesh *m);
/* Drop a reference; frees the mesh when none are left. NULL is allowed. */
void m3_mesh_free(RsCtx *ctx, M3Mesh *m);

/* Generators. Each returns a new mesh (one reference) or NULL with
 * ctx->err naming the solid and the bad argument, e.g. "cone: segments must
 * be between 3 and 65536 (got 0)" or "box: size must be positive and finite".
 * Sizes are full extents (box w along x, h along y, d along z); radii r. */
M3Mesh *m3_box(RsCtx *ctx, double w, double h, double d);
M3Mesh *m3_cube(RsCtx *ctx, double s);
/* Base (radius r) at y = -h/2, apex at y = +h/2; segments side triangles
 * plus one base polygon. */
M3Mesh *m3_cone(RsCtx *ctx, double r, double h, int segments);
/* Bottom radius r1 at y = -h/2, top radius r2 at y = +h/2 (either may be 0,
 * not both); segments side quads plus cap polygons. */
M3Mesh *m3_frustum(RsCtx *ctx, double r1, double r2, double h, int segments);
M3Mesh *m3_cylinder(RsCtx *ctx, double r, double h, int segments);
/* UV sphere: `segments` around y, `rings` from pole to pole (>= 2): triangles
 * at the poles, quads between; segments*rings faces. */
M3Mesh *m3_sphere(RsCtx *ctx, double r, int segments, int rings);
/* Regular `sides`-gon base of circumradius r at y = -h/2, apex at +h/2. */
M3Mesh *m3_pyramid(RsCtx *ctx, int sides, double r, double h);
/* Regular `sides`-gon prism, circumradius r, from y = -h/2 to +h/2. */
M3Mesh *m3_prism(RsCtx *ctx, int sides, double r, double h);
/* Torus about the y axis: ring radius R (centre to tube centre), tube radius
 * r < R; `segments` around the ring, `rings` around the tube. */
M3Mesh *m3_torus(RsCtx *ctx, double R, double r, int segments, int rings);
/* Flat grid in the xz plane at y = 0 facing +y: w along x, d along z, nx by
 * nz quads (1..M3_MAX_SEGMENTS each). An open surface. */
M3Mesh *m3_grid(RsCtx *ctx, double w, double d, int nx, int nz);
/* m3_grid(w, d, 1, 1). */
M3Mesh *m3_plane(RsCtx *ctx, double w, double d);

/* A mesh from lists: nverts positions, nfaces faces where face f has
 * fcount[f] indices (0-based) taken in order from idx. Checks: nverts >= 1,
 * 1 <= nfaces <= max_faces (0 = M3_MAX_FACES), every face has >= 3 indices,
 * every index in range, every coordinate finite. Errors read "mesh: face 2
 * index 9 out of range (8 vertices)", "mesh: face 0 has 2 vertices (at least
 * 3 needed)", "mesh: vertex 4 is not finite". Zero-area faces are allowed
 * (they draw nothing). */
M3Mesh *m3_mesh_new(RsCtx *ctx, const M3Vec3 *v, int nverts, const int *idx,
                    const int *fcount, int nfaces, long max_faces);

/* A deep copy (one reference). */
M3Mesh *m3_mesh_clone(RsCtx *ctx, const M3Mesh *m);

/* Number of edges shared by other than exactly two faces (0 for a closed
 * 2-manifold) and, through *inconsistent, the number of shared edges whose
 * two faces traverse it in the same direction (0 when winding is
 * consistent). RS_ERR on out of memory. */
int m3_mesh_check_closed(RsCtx *ctx, const M3Mesh *m, long *open_edges, long *inconsistent);

/* {====== Wavefront OBJ ======} */

typedef struct M3ObjOpts {
    bool triangulate;  /* fan-triangulate polygons (else keep them as faces) */
    long max_faces;    /* limit on faces after triangulation; 0 = M3_MAX_FACES */
    long max_verts;    /* limit on v lines; 0 = 4 * M3_MAX_FACES */
} M3ObjOpts;

/* Parse OBJ text (len bytes, need not be NUL-terminated). Understands v
 * (x y z [w], extra numbers ignored), vn, vt (ignored), f with v, v/vt,
 * v//vn and v/vt/vn corners, 1-based indices (which may name vertices
 * defined later in the file) and negative indices (relative to the vertices
 * so far); ignores comments, o, g, s, usemtl, mtllib, l, p and other
 * statements. Normals are computed when the
 * file has none. Errors read "malformed OBJ: line 12: face index 40 out of
 * range (31 vertices)". opts may be NULL (keep polygons, default limits).
 * Counts one unit of work (rs_tick) per byte read and per face corner built;
 * a stop request makes it return NULL with ctx->stopped set. */
M3Mesh *m3_obj_parse(RsCtx *ctx, const char *text, size_t len, const M3ObjOpts *opts);
/* Read and parse an OBJ file ("cannot read 'x.obj': No such file or
 * directory"; the file may be at most 256 MiB). */
M3Mesh *m3_obj_load(RsCtx *ctx, const char *path, const M3ObjOpts *opts);

/* {====== Scene ======} */

/* How a solid draws. */
typedef enum M3Draw {
    M3_DRAW_FILLED = 0,    /* filled faces */
    M3_DRAW_WIREFRAME = 1, /* edges only */
    M3_DRAW_OUTLINED = 2   /* filled faces with their edges drawn on top */
} M3Draw;

/* A solid's look when it is added to a scene. */
typedef struct M3Style {
    RsPaint fill;            /* face colour (opaque; alpha is ignored) */
    const RsPaint *faces;    /* per-face colours (face f uses faces[f % nfaces_fill]), or NULL */
    int nfaces_fill;         /* entries in faces */
    RsPaint edge;            /* edge colour for wireframe and outlines */
    M3Draw draw;             /* filled, wireframe or outlined */
} M3Style;

/* One solid in a scene. */
typedef struct M3Solid {
    M3Mesh *mesh;        /* one reference held by the scene */
    M3Mat4 model;        /* model-to-world transform */
    RsPaint fill;        /* colour of faces without their own (opaque COPY; set by m3_scene_add) */
    RsPaint *faces;      /* owned, mesh->nfaces colours, or NULL */
    RsPaint edge;        /* edge colour (opaque COPY) */
    M3Draw draw;         /* filled, wireframe or outlined */
} M3Solid;

typedef enum M3ProjKind {
    M3_PROJ_PERSPECTIVE = 0, /* gluPerspective */
    M3_PROJ_ORTHO = 1,       /* glOrtho, height world units tall */
    M3_PROJ_OBLIQUE = 2      /* orthographic after an oblique shear */
} M3ProjKind;

/* Named parallel views: where the camera is put around its target. */
typedef enum M3View {
    M3_VIEW_KEEP = 0,  /* keep the camera as it is */
    M3_VIEW_FRONT,     /* from +z, looking down -z, y up */
    M3_VIEW_TOP,       /* from +y, looking down -y, -z up (plan view) */
    M3_VIEW_SIDE,      /* from +x, looking down -x, y up (right side view) */
    M3_VIEW_ISOMETRIC  /* from direction (1,1,1), y up */
} M3View;

typedef struct M3Camera {
    M3Vec3 eye;  /* where the camera is */
    M3Vec3 at;   /* the point it looks at (!= eye) */
    M3Vec3 up;   /* up direction (not parallel to at - eye) */
} M3Camera;

typedef struct M3Projection {
    M3ProjKind kind;  /* perspective, orthographic or oblique */
    double fov;       /* perspective: vertical field of view in degrees, in (0, 180) */
    double near;      /* near plane distance (> 0 for perspective) */
    double far;       /* far plane distance (> near) */
    double height;    /* parallel: height of the view volume in world units (> 0) */
    double angle;     /* oblique: angle of the receding axis in degrees */
    double factor;    /* oblique: receding foreshortening, 1 cavalier, 0.5 cabinet */
} M3Projection;

/* What render counts; a lab report quotes these. */
typedef struct M3Stats {
    long long faces_in;       /* faces of all solids submitted */
    long long faces_culled;   /* removed by the back-face test */
    long long faces_clipped;  /* cut by a view-volume plane (partly visible) */
    long long faces_outside;  /* wholly outside the view volume */
    long long polygons;       /* polygons that reached the rasterizer (after clipping) */
    long long triangles;      /* triangles filled (convex polygons as fans; 0 for scanline) */
    long long pixels_written; /* colour writes, overdraw included */
    long long depth_tests;    /* z-buffer compares, or scanline depth evaluations */
    long long spans;          /* row spans filled (split scanline spans count each part) */
    long long lines;          /* edge segments drawn */
    long long sort_tests;     /* painter: Newell overlap tests; bsp: polygon-plane tests */
    long long reorders;       /* painter: polygons moved by the overlap tests */
    long long unresolved;     /* painter: overlaps it could not order (cycles, intersections) */
    long long splits;         /* bsp: polygons split; scanline: spans split at crossings */
    long long bsp_nodes;      /* bsp: nodes in the tree */
} M3Stats;

typedef struct M3Scene {
    M3Solid *solids;   /* owned, nsolids entries in submission order */
    int nsolids;       /* solids added */
    int cap;           /* allocated entries */
    long long nfaces;  /* faces over all solids */
    long long max_faces; /* limit on nfaces (default 4 * M3_MAX_FACES) */
    M3Camera cam;      /* the camera */
    M3Projection proj; /* the projection */
    int vx, vy, vw, vh; /* viewport in canvas pixels; vw == 0 means the whole canvas */
    M3Stats stats;     /* counts of the last render */
    float *depth;      /* last render's window depth (0 near, 1 far, +inf empty), or NULL */
    int dw, dh;        /* size of depth (the canvas image size) */
} M3Scene;

/* New empty scene: camera eye (0,0,6) at (0,0,0) up (0,1,0); perspective
 * fov 60, near 0.1, far 100; whole-canvas viewport. NULL on out of memory. */
M3Scene *m3_scene_new(RsCtx *ctx);
void m3_scene_free(RsCtx *ctx, M3Scene *sc);
/* Remove every solid (camera, projection and viewport stay). */
void m3_scene_clear(RsCtx *ctx, M3Scene *sc);

/* A default look: light gray fill, black edges, filled. */
void m3_style_default(M3Style *st);

/* Add a solid: takes a reference to mesh, copies the style's colours.
 * RS_ERR if the transform is not finite or the scene would exceed
 * max_faces, or out of memory. */
int m3_scene_add(RsCtx *ctx, M3Scene *sc, M3Mesh *mesh, const M3Mat4 *model,
                 const M3Style *style);

/* Camera; RS_ERR (and no change) on eye == at, a bad up or non-finite input. */
int m3_scene_camera(RsCtx *ctx, M3Scene *sc, M3Vec3 eye, M3Vec3 at, M3Vec3 up);
/* Perspective projection; fov in (0,180) exclusive, 0 < near < far, finite:
 * "perspective: fov must be between 0 and 180 degrees, exclusive (got 180)". */
int m3_scene_perspective(RsCtx *ctx, M3Scene *sc, double fov, double near, double far);
/* Orthographic projection height world units tall (near < far, any sign),
 * optionally moving the camera to a named view around its target at its
 * current distance. */
int m3_scene_orthographic(RsCtx *ctx, M3Scene *sc, M3View view, double height,
                          double near, double far);
/* Oblique projection seen from the front view: points at depth d behind the
 * target shift by factor*d along the direction `angle` (degrees from +x,
 * counter-clockwise). factor 1 is cavalier, 0.5 cabinet; factor in (0, 10]. */
int m3_scene_oblique(RsCtx *ctx, M3Scene *sc, double factor, double angle, double height,
                     double near, double far);
/* Viewport: draw into canvas pixels x..x+w-1, y..y+h-1 (w, h >= 1). */
int m3_scene_viewport(RsCtx *ctx, M3Scene *sc, int x, int y, int w, int h);
/* Back to the whole canvas. */
void m3_scene_viewport_reset(M3Scene *sc);

/* The view and projection matrices the scene uses for an aspect ratio
 * (viewport width / height). RS_ERR on a bad camera. */
int m3_scene_matrices(RsCtx *ctx, const M3Scene *sc, double aspect, M3Mat4 *view,
                      M3Mat4 *proj);

/* {====== Rendering ======} */

typedef enum M3Hsr {
    M3_HSR_NONE = 0,     /* faces in submission order, no depth */
    M3_HSR_ZBUFFER = 1,  /* image-space depth buffer */
    M3_HSR_SCANLINE = 2, /* edge table, active edge list, per-span depth */
    M3_HSR_PAINTER = 3,  /* depth sort with Newell's overlap tests */
    M3_HSR_BSP = 4       /* binary space partitioning tree, back to front */
} M3Hsr;

typedef enum M3Shading {
    M3_SHADE_FLAT = 0,  /* Lambert per face, light at the eye, plus ambient */
    M3_SHADE_NONE = 1   /* the exact fill colours */
} M3Shading;

typedef struct M3RenderOpts {
    M3Hsr hsr;          /* the visible-surface method */
    bool backface;      /* cull faces turned away first (with any method) */
    M3Shading shading;  /* flat Lambert or none */
} M3RenderOpts;

/* Ambient and diffuse weights of flat shading: I = A + D * |n . l|. */
#define M3_AMBIENT 0.2
#define M3_DIFFUSE 0.8

/* Parse a method name: "none", "backface", "zbuffer", "scanline",
 * "painter", "bsp", or "backface+METHOD" (also "backface,METHOD"). Fills
 * o->hsr and o->backface (shading untouched). RS_ERR "unknown hidden-surface
 * method 'x' (expected none, backface, zbuffer, scanline, painter or bsp)". */
int m3_parse_hsr(RsCtx *ctx, const char *name, M3RenderOpts *o);

/* Render the scene into cv (within the viewport and cv's clip rectangle),
 * over what is there. Fills sc->stats and sc->depth. Returns RS_OK, RS_ERR
 * (out of memory, non-finite geometry after transformation, a bad camera)
 * or RS_STOP when the tick hook asked to stop. */
int m3_render(RsCtx *ctx, M3Scene *sc, RsCanvas *cv, const M3RenderOpts *o);

/* The depth buffer of the last render as an opaque gray image (canvas
 * size): covered pixels run linearly from white (nearest depth in the image)
 * to gray 48 (farthest), empty pixels are black. NULL with "depth: nothing
 * has been rendered yet" before any render. */
RsImage *m3_depth_image(RsCtx *ctx, const M3Scene *sc);

/* Print stats as "faces in 12, culled 6, ..." into buf (NUL-terminated).
 * Returns the length the full text needs. */
int m3_stats_format(const M3Stats *st, char *buf, size_t n);

#endif

/* m3_bsp: binary space partitioning (Fuchs, Kedem and Naylor 1980), an
 * object-space method. The faces (in world space, after culling and shading)
 * are inserted one by one into a tree whose nodes are the planes of faces:
 * a face goes down the side of each node's plane it lies on, is kept with
 * the node if it is coplanar, and is split in two by the plane if it spans
 * it. Walking the tree with the far side of every plane first (as seen from
 * the centre of projection, a point or a direction) lists the faces back to
 * front, and painting them in that order needs no depth comparisons at all.
 * Zero-area faces have no plane and are left out. Building is O(n^2) for a
 * convex solid (the tree is a chain), so this is a method for lab-sized
 * scenes; the tick hook bounds it. */
#include "m3_int.h"

#include <string.h>

typedef struct BNode {
    M3Vec3 n;    /* unit normal of the node's plane n.x + d = 0 */
    double d;
    int polys;   /* first face of the node's coplanar list, -1 if none */
    int last;    /* last face of that list */
    int front;   /* child on the normal's side, or -1 */
    int back;    /* child on the other side, or -1 */
} BNode;

typedef struct Bsp {
    M3R *r;
    M3WList *l;
    BNode *nodes;    /* the tree; node 0 is the root */
    size_t nn, capn;
    int *next;       /* per face: next face in its node's list */
    size_t capnext;
    double eps;      /* distance counted as "on the plane" */
    M3Vec3 *tv;      /* scratch copy of one face's vertices */
    uint8_t *te;     /* and its edge flags */
    double *td;      /* and their distances to a plane */
    size_t capt;
    M3Vec3 *pv;      /* scratch for a split piece (2n+1 vertices) */
    uint8_t *pe;
    M3Vec4 *cl;      /* scratch clip-space vertices */
    size_t capp;
    int *stack;      /* work stack: (face, node) pairs or traversal frames */
    size_t caps;
} Bsp;


int m3_wlist_add(RsCtx *ctx, M3WList *l, const M3Vec3 *v, const uint8_t *e, int n,
                 uint8_t flags, const RsPaint *paint, const RsPaint *edgepaint)
{
    size_t capp = (size_t)l->capp, cv = l->capv, ce = l->capv;
    if (rs_grow(ctx, (void **)&l->p, &capp, (size_t)l->np + 1, sizeof *l->p) != RS_OK ||
        rs_grow(ctx, (void **)&l->v, &cv, l->nv + (size_t)n, sizeof *l->v) != RS_OK ||
        rs_grow(ctx, (void **)&l->e, &ce, l->nv + (size_t)n, 1) != RS_OK)
        return RS_ERR;
    l->capp = (int)capp;
    l->capv = cv;
    memcpy(l->v + l->nv, v, (size_t)n * sizeof *v);
    memcpy(l->e + l->nv, e, (size_t)n);
    M3WPoly *p = &l->p[l->np++];
    p->first = (int)l->nv;
    p->n = n;
    p->flags = flags;
    p->paint = *paint;
    p->edge = *edgepaint;
    l->nv += (size_t)n;
    return RS_OK;
}

void m3_wlist_free(RsCtx *ctx, M3WList *l)
{
    rs_free(ctx, l->p);
    rs_free(ctx, l->v);
    rs_free(ctx, l->e);
    memset(l, 0, sizeof *l);
}

/* Copy face k's vertices into the scratch (the pool may move while it is
 * split). */
static int load_face(Bsp *b, int k)
{
    const M3WPoly *p = &b->l->p[k];
    size_t c1 = b->capt, c2 = b->capt, c3 = b->capt;
    if (rs_grow(b->r->ctx, (void **)&b->tv, &c1, (size_t)p->n, sizeof *b->tv) != RS_OK ||
        rs_grow(b->r->ctx, (void **)&b->te, &c2, (size_t)p->n, 1) != RS_OK ||
        rs_grow(b->r->ctx, (void **)&b->td, &c3, (size_t)p->n, sizeof *b->td) != RS_OK)
        return RS_ERR;
    b->capt = c1;
    memcpy(b->tv, b->l->v + p->first, (size_t)p->n * sizeof *b->tv);
    memcpy(b->te, b->l->e + p->first, (size_t)p->n);
    return RS_OK;
}

/* Room in the face lists for every face so far. */
static int ensure_next(Bsp *b)
{
    return rs_grow(b->r->ctx, (void **)&b->next, &b->capnext, (size_t)b->l->np + 1, sizeof *b->next);
}

/* Room for n vertices in the piece and clip scratch. */
static int piece_room(Bsp *b, int n)
{
    size_t need = 2 * (size_t)n + 1, c1 = b->capp, c2 = b->capp, c3 = b->capp;
    if (rs_grow(b->r->ctx, (void **)&b->pv, &c1, need, sizeof *b->pv) != RS_OK ||
        rs_grow(b->r->ctx, (void **)&b->pe, &c2, need, 1) != RS_OK ||
        rs_grow(b->r->ctx, (void **)&b->cl, &c3, need, sizeof *b->cl) != RS_OK)
        return RS_ERR;
    b->capp = c1;
    return RS_OK;
}

/* A new node holding face k (which must have area); returns its index. */
static int new_node(Bsp *b, int k)
{
    if (ensure_next(b) != RS_OK ||
        rs_grow(b->r->ctx, (void **)&b->nodes, &b->capn, b->nn + 1, sizeof *b->nodes) != RS_OK)
        return -1;
    const M3WPoly *p = &b->l->p[k];
    const M3Vec3 *v = b->l->v + p->first;
    M3Vec3 n = {0, 0, 0}, c = {0, 0, 0};
    for (int i = 0; i < p->n; i++) { /* Newell's normal and the centroid */
        const M3Vec3 *a = &v[i], *q = &v[i + 1 < p->n ? i + 1 : 0];
        n.x += (a->y - q->y) * (a->z + q->z);
        n.y += (a->z - q->z) * (a->x + q->x);
        n.z += (a->x - q->x) * (a->y + q->y);
        c = m3_add(c, *a);
    }
    BNode *nd = &b->nodes[b->nn];
    nd->n = m3_normalize(n);
    nd->d = -m3_dot(nd->n, m3_mulv(c, 1.0 / p->n));
    nd->polys = nd->last = k;
    nd->front = nd->back = -1;
    b->next[k] = -1;
    b->r->st->bsp_nodes++;
    return (int)b->nn++;
}

/* One piece of a split: the vertices on side `sign` (+1 front, -1 back) of
 * the plane, with the crossing points, computed from the front end of each
 * edge so that neighbours split identically. Appends the piece as a face. */
static int add_piece(Bsp *b, const M3WPoly *src, int n, int sign)
{
    if (piece_room(b, n) != RS_OK)
        return RS_ERR;
    M3Vec3 *out = b->pv;
    uint8_t *oe = b->pe;
    int m = 0;
    for (int i = 0; i < n; i++) {
        int j = i + 1 < n ? i + 1 : 0;
        double di = b->td[i] * sign, dj = b->td[j] * sign;
        bool iin = di >= -b->eps, jin = dj >= -b->eps, ion = fabs(di) <= b->eps;
        bool jon = fabs(dj) <= b->eps;
        if (iin) {
            out[m] = b->tv[i];
            oe[m++] = (!jin && ion) ? 0 : b->te[i];
        }
        if (iin != jin && !(iin ? ion : jon)) {
            int f = b->td[i] > 0 ? i : j, k = f == i ? j : i; /* f: the front end */
            double t = b->td[f] / (b->td[f] - b->td[k]);
            out[m] = m3_add(b->tv[f], m3_mulv(m3_sub(b->tv[k], b->tv[f]), t));
            oe[m++] = iin ? 0 : b->te[i];
        }
    }
    return m3_wlist_add(b->r->ctx, b->l, out, oe, m, src->flags, &src->paint, &src->edge);
}

/* Push (face, node) on the work stack. */
static int push2(Bsp *b, size_t *top, int face, int node)
{
    if (rs_grow(b->r->ctx, (void **)&b->stack, &b->caps, *top + 2, sizeof *b->stack) != RS_OK)
        return RS_ERR;
    b->stack[(*top)++] = face;
    b->stack[(*top)++] = node;
    return RS_OK;
}

/* Send face k to child slot *child of node nd: a new node if it is empty. */
static int descend(Bsp *b, size_t *top, int k, int nd, bool front)
{
    int child = front ? b->nodes[nd].front : b->nodes[nd].back;
    if (child >= 0)
        return push2(b, top, k, child);
    int c = new_node(b, k);
    if (c < 0)
        return RS_ERR;
    if (front)
        b->nodes[nd].front = c;
    else
        b->nodes[nd].back = c;
    return RS_OK;
}

/* Classify face k against node nd and move it on: keep, descend or split. */
static int place(Bsp *b, size_t *top, int k, int nd)
{
    if (load_face(b, k) != RS_OK || ensure_next(b) != RS_OK)
        return RS_ERR;
    const BNode *node = &b->nodes[nd];
    int n = b->l->p[k].n, nf = 0, nb = 0;
    for (int i = 0; i < n; i++) {
        b->td[i] = m3_dot(node->n, b->tv[i]) + node->d;
        nf += b->td[i] > b->eps;
        nb += b->td[i] < -b->eps;
    }
    b->r->st->sort_tests++;
    if (!nf && !nb) { /* coplanar: joins the node's list */
        b->next[k] = -1;
        b->next[b->nodes[nd].last] = k;
        b->nodes[nd].last = k;
        return RS_OK;
    }
    if (!nb || !nf)
        return descend(b, top, k, nd, nf > 0);
    M3WPoly src = b->l->p[k];
    b->r->st->splits++;
    if (add_piece(b, &src, n, +1) != RS_OK || descend(b, top, b->l->np - 1, nd, true) != RS_OK)
        return RS_ERR;
    if (add_piece(b, &src, n, -1) != RS_OK ||
        descend(b, top, b->l->np - 1, nd, false) != RS_OK)
        return RS_ERR;
    return RS_OK;
}

/* Twice the area of face k is not zero (it has a plane). */
static bool has_area(const Bsp *b, int k)
{
    const M3WPoly *p = &b->l->p[k];
    M3Vec3 n = {0, 0, 0};
    const M3Vec3 *v = b->l->v + p->first;
    for (int i = 0; i < p->n; i++) {
        const M3Vec3 *a = &v[i], *q = &v[i + 1 < p->n ? i + 1 : 0];
        n.x += (a->y - q->y) * (a->z + q->z);
        n.y += (a->z - q->z) * (a->x + q->x);
        n.z += (a->x - q->x) * (a->y + q->y);
    }
    return m3_length(n) > 0;
}

/* Insert every face of the list (the list grows with split pieces). */
static int build(Bsp *b)
{
    int nfaces = b->l->np;
    for (int k = 0; k < nfaces; k++) {
        if (!has_area(b, k))
            continue;
        if (b->nn == 0) {
            if (new_node(b, k) < 0)
                return RS_ERR;
            continue;
        }
        size_t top = 0;
        if (push2(b, &top, k, 0) != RS_OK)
            return RS_ERR;
        while (top > 0) {
            int nd = b->stack[--top], f = b->stack[--top];
            if (place(b, &top, f, nd) != RS_OK)
                return RS_ERR;
        }
        if (m3_tick(b->r) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* Emit face k: to clip space, then clip and project like any face. */
static int emit_face(Bsp *b, int k)
{
    const M3WPoly *p = &b->l->p[k];
    if (piece_room(b, p->n) != RS_OK)
        return RS_ERR;
    M3Vec4 *clip = b->cl;
    for (int i = 0; i < p->n; i++) {
        const M3Vec3 *v = &b->l->v[p->first + i];
        M3Vec4 q = {v->x, v->y, v->z, 1.0};
        clip[i] = m3_apply4(&b->r->pv, q);
    }
    return m3_emit(b->r, clip, b->l->e + p->first, p->n, p->flags, &p->paint, &p->edge);
}

/* In-order walk, far side first; frames are (node, stage) pairs. */
static int walk(Bsp *b)
{
    const M3Vec4 c = b->r->cop;
    size_t top = 0;
    if (b->nn == 0 || push2(b, &top, 0, 0) != RS_OK)
        return b->nn == 0 ? RS_OK : RS_ERR;
    while (top > 0) {
        int nd = b->stack[top - 2], stage = b->stack[top - 1];
        const BNode *node = &b->nodes[nd];
        double side = m3_dot(node->n, m3_vec3(c.x, c.y, c.z)) + node->d * c.w;
        int fars = side > 0 ? node->back : node->front, nears = side > 0 ? node->front : node->back;
        b->stack[top - 1] = stage + 1;
        if (stage == 0 && fars >= 0 && push2(b, &top, fars, 0) != RS_OK)
            return RS_ERR;
        if (stage == 1) {
            for (int k = node->polys; k >= 0; k = b->next[k])
                if (emit_face(b, k) != RS_OK)
                    return RS_ERR;
            if (nears >= 0 && push2(b, &top, nears, 0) != RS_OK)
                return RS_ERR;
        }
        if (stage == 2)
            top -= 2;
    }
    return RS_OK;
}

/* The distance that counts as on a plane, relative to the scene's size. */
static double scene_eps(const M3WList *l)
{
    double s = 0;
    for (size_t i = 0; i < l->nv; i++)
        s = fmax(s, fmax(fabs(l->v[i].x), fmax(fabs(l->v[i].y), fabs(l->v[i].z))));
    return 1e-9 * (1 + s);
}

int m3_bsp(M3R *r)
{
    M3WList *l = r->world;
    Bsp b;
    memset(&b, 0, sizeof b);
    b.r = r;
    b.l = l;
    b.eps = scene_eps(l);
    int rc = build(&b);
    if (rc == RS_OK)
        rc = walk(&b);
    rs_free(r->ctx, b.nodes);
    rs_free(r->ctx, b.next);
    rs_free(r->ctx, b.tv);
    rs_free(r->ctx, b.te);
    rs_free(r->ctx, b.td);
    rs_free(r->ctx, b.pv);
    rs_free(r->ctx, b.pe);
    rs_free(r->ctx, b.cl);
    rs_free(r->ctx, b.stack);
    return rc; /* the faces were painted as they were emitted (M3_PAINT) */
}

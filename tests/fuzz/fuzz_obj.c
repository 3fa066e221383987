/*
 * fuzz_obj: libFuzzer target for the Wavefront OBJ reader (m3_obj_parse in
 * runtime/render3d) and what a loaded mesh meets first: the closedness
 * check and a copy. Polygons are kept or fan-triangulated (by the input's
 * length, so both paths are fuzzed); the face limit is small so that huge
 * inputs end as the limit error. A mesh that loads must be well formed.
 */
#include "fuzz_rs.h"
#include "render3d/m3.h"

#include <math.h>

enum { MAX_FACES = 20000, WORK_BUDGET = 20000000 };
#define MEM_CAP ((size_t)64 << 20)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Every index in range, every coordinate finite. */
static void check_mesh(const M3Mesh *m)
{
    if (m->nverts < 1 || m->nfaces < 1 || m->nfaces > MAX_FACES)
        abort();
    for (int i = 0; i < m->nverts; i++)
        if (!isfinite(m->v[i].x) || !isfinite(m->v[i].y) || !isfinite(m->v[i].z))
            abort();
    for (int f = 0; f < m->nfaces; f++) {
        if (m->fstart[f + 1] - m->fstart[f] < 3)
            abort();
        for (int k = m->fstart[f]; k < m->fstart[f + 1]; k++)
            if (m->fidx[k] < 0 || m->fidx[k] >= m->nverts)
                abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FuzzRs f;
    fuzz_rs_init(&f, MEM_CAP, WORK_BUDGET);
    M3ObjOpts o = {size & 1, MAX_FACES, 4 * MAX_FACES};
    M3Mesh *m = m3_obj_parse(&f.ctx, (const char *)data, size, &o);
    if (m) {
        check_mesh(m);
        long open = 0, bad = 0;
        if (m3_mesh_check_closed(&f.ctx, m, &open, &bad) != RS_OK)
            fuzz_rs_reason(&f);
        M3Mesh *c = m3_mesh_clone(&f.ctx, m);
        if (c)
            check_mesh(c);
        m3_mesh_free(&f.ctx, c);
        m3_mesh_free(&f.ctx, m);
    } else {
        fuzz_rs_reason(&f);
    }
    fuzz_rs_done(&f);
    return 0;
}

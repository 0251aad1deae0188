"""Atlas mode: one photo per triangle, chosen by an MRF, baked without blending.

Seed 001 (2.4-2.5): geologists keep the photo's own pixels, so every triangle takes its
colour from exactly one photo. The choice minimises

    E(l) = sum_f D(f, l_f) + smoothness * sum_{f~g} [l_f != l_g]

over edge-adjacent triangles (Potts), with the data term

    D(f, i) = (1 - q_fi / max_j q_fj) + consistency * min(1, |c_fi - m_f|_inf / tau)

where q_fi is the number of pixels triangle f covers in photo i (effective resolution:
it already falls with distance and viewing angle), c_fi the gain-corrected colour of f's
centroid in photo i and m_f the per-channel median over the photos that see it (photo
consistency: a tree in one photo makes that photo expensive for the wall behind it).
Photos that do not see a triangle are not allowed for it. The optimiser is
alpha-expansion with graph cuts (PyMaxflow, Boykov-Kolmogorov max-flow).

Charts are the connected groups of triangles that chose the same photo; each is laid
out as its projection into that photo (about one texel per photo pixel), packed into
pages and baked by the resampling shader with the chart's photo as the only candidate.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from gltex.camera import Camera
from gltex.errors import InputError
from gltex.facades import face_adjacency
from gltex.mesh import Mesh
from gltex.texturing.colour import ColourObservations
from gltex.texturing.packing import pack_shelves
from gltex.texturing.resample import PageLayout
from gltex.zbuffer import Visibility
from gltex.zbuffer.culling import signed_pixel_areas

PAD = 2
INFEASIBLE = 1e6


@dataclass(frozen=True)
class Chart:
    """A group of triangles textured from one photo, and where it went in the atlas."""

    chart_id: int
    photo: int
    faces: np.ndarray
    page: int
    x: int
    y: int
    width: int
    height: int
    gsd: float          # metres per texel at the chart's mean depth
    gsd_photo: float
    candidates: tuple[int, ...]

    @property
    def label(self) -> str:
        return f"chart_{self.chart_id}"


def pair_pixel_areas(cameras: list[Camera], vertices: np.ndarray, faces: np.ndarray,
                     pairs: sp.csr_matrix) -> np.ndarray:
    """Unsigned pixel area of every (photo, triangle) pair stored in ``pairs`` (n_photos,
    n_faces) CSR (its sparsity only), in the order of ``pairs.data``: the triangle
    projected into the photo (unclipped, ignoring occlusion, through the distortion at
    the corners). Each photo projects every vertex once (a mesh has about half as many
    vertices as triangles, and each triangle is in most photos' pairs) and takes its
    own row of pairs, so no photo scans the others'."""
    out = np.zeros(pairs.nnz)
    for i, cam in enumerate(cameras):
        a, b = pairs.indptr[i], pairs.indptr[i + 1]
        if a == b:
            continue
        px = cam.project(vertices)[0][faces[pairs.indices[a:b]]]  # (k, 3, 2) corners
        out[a:b] = np.abs(signed_pixel_areas(px))
    return out


def data_costs(vis: Visibility, centroid_obs: ColourObservations | None, gains: np.ndarray,
               *, cameras: list[Camera] | None = None, vertices: np.ndarray | None = None,
               faces: np.ndarray | None = None, consistency: float = 1.0,
               occlusion: float = 1.0, tau: float = 40.0,
               deviation: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
               ) -> sp.csr_matrix:
    """(n_faces, n_images) sparse data term D (only feasible entries stored, + 1e-3 so
    that stored zeros stay stored). With cameras/vertices/faces, a photo that sees only
    part of a triangle (the rest hidden by other geometry) pays ``occlusion`` times the
    hidden fraction, so triangles take photos that see them whole. ``deviation``: the
    result of ``colour_deviation(centroid_obs, gains, ...)`` if the caller has it."""
    by_photo = vis.pixel_counts.tocsr()
    if not by_photo.has_canonical_format:
        by_photo = by_photo.copy()
        by_photo.sum_duplicates()
    counts = by_photo.T.tocsr().astype(np.float64)  # faces x images
    qmax = counts.max(axis=1).toarray().ravel()
    coo = counts.tocoo()
    face, img, q = coo.row, coo.col, coo.data
    cost = 1.0 - q / np.maximum(qmax[face], 1.0)
    if cameras is not None and occlusion > 0:
        # the pairs' areas photo by photo, then into the faces x images order by the same
        # transpose that gave ``counts`` (one structure, so one order)
        area_by_photo = sp.csr_matrix((pair_pixel_areas(cameras, vertices, faces, by_photo),
                                       by_photo.indices, by_photo.indptr),
                                      shape=by_photo.shape)
        area = area_by_photo.T.tocsr().data
        seen = np.clip(q / np.maximum(area, 1.0), 0.0, 1.0)
        cost = cost + occlusion * np.where(area >= 4.0, 1.0 - seen, 0.0)
    if centroid_obs is not None and centroid_obs.photo and consistency > 0:
        ph, fc, dev = (deviation if deviation is not None
                       else colour_deviation(centroid_obs, gains, vis.n_faces))
        colour = np.full(len(face), 0.5)  # unknown where the centroid itself is hidden
        key_obs = fc.astype(np.int64) * vis.n_images + ph  # ascending (colour_deviation)
        key = face.astype(np.int64) * vis.n_images + img
        pos = np.minimum(np.searchsorted(key_obs, key), len(key_obs) - 1)
        hit = key_obs[pos] == key
        colour[hit] = np.minimum(1.0, dev[pos[hit]] / tau)
        cost = cost + consistency * colour
    return sp.csr_matrix((cost + 1e-3, (face, img)), shape=(vis.n_faces, vis.n_images))


def colour_deviation(obs: ColourObservations, gains: np.ndarray, n_faces: int
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(photo, face, deviation) per (photo, triangle) pair observed, ordered by
    face * n_photos + photo: the largest channel
    difference (8-bit units) between the photo's gain-corrected colour of one of the
    triangle's sample points and the median over the photos that see that point, the
    largest over the triangle's points.

    The observations arrive photo by photo (``ColourObservations.add`` per photo, in
    photo order), each photo's points ascending: a stable sort by point (timsort over
    that many sorted runs) groups them with the photos ascending in each group, and
    with one sample point per triangle in triangle order (the centroids) that is
    already the result's order; otherwise a second stable sort orders them."""
    ph = np.concatenate(obs.photo)
    pt = np.concatenate(obs.point)
    n_photos = len(gains)
    if ph.size == 0:
        return ph, ph.copy(), np.zeros(0)
    by_point = np.argsort(pt, kind="stable")
    dev = None
    for c in range(obs.rgb[0].shape[1]):
        # one channel at a time, in place: (n,) temporaries instead of (n, 3) ones, whose
        # fresh pages cost more than the arithmetic on them
        v = np.concatenate([rgb[:, c] for rgb in obs.rgb]).astype(np.float64, copy=False)
        v *= gains[ph, c]  # gain-corrected
        v -= _median_per_group(pt, v[:, None], len(obs.points), order=by_point)[pt, 0]
        np.abs(v, out=v)
        dev = v if dev is None else np.maximum(dev, v, out=dev)
    views = np.bincount(pt, minlength=len(obs.points))
    dev = np.where(views[pt] >= 2, dev, 0.0)  # one view: nothing to compare with
    face = obs.point_face[pt]
    key = face * n_photos + ph
    photo_major = bool(np.all(ph[1:] >= ph[:-1]))
    one_point_per_face = bool(np.all(obs.point_face[1:] > obs.point_face[:-1]))
    if photo_major and one_point_per_face:
        order = by_point
    else:
        order = np.argsort(face if photo_major else key, kind="stable")
    key = key[order]
    first = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    uniq = key[first]
    # the worst deviation of each pair (devs are >= 0 or NaN, as maximum.at from 0 gave)
    worst = np.maximum.reduceat(dev[order], first)
    return uniq % n_photos, uniq // n_photos, worst


def suspect_photos(centroid_obs: ColourObservations, gains: np.ndarray, n_faces: int,
                   n_photos: int, *, tau: float = 40.0, min_views: int = 3,
                   deviation: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
                   ) -> sp.csr_matrix:
    """(n_faces, n_photos) sparse bool: photos whose colour of a triangle disagrees with
    the median of at least ``min_views`` photos by more than ``tau`` (an object in front
    of the surface that the model does not have, such as a tree). ``deviation``: the
    result of ``colour_deviation(centroid_obs, gains, n_faces)`` if the caller has it."""
    if not centroid_obs.photo:
        return sp.csr_matrix((n_faces, n_photos), dtype=bool)
    ph, fc, dev = (deviation if deviation is not None
                   else colour_deviation(centroid_obs, gains, n_faces))
    pts = np.concatenate(centroid_obs.point)
    views = np.zeros(n_faces, np.int64)
    np.maximum.at(views, centroid_obs.point_face[pts],
                  np.bincount(pts, minlength=len(centroid_obs.points))[pts])
    bad = (dev > tau) & (views[fc] >= min_views)
    return sp.csr_matrix((np.ones(int(bad.sum()), bool), (fc[bad], ph[bad])),
                         shape=(n_faces, n_photos))


_MEDIAN_BLOCK_CELLS = 1 << 20  # cells of one dense block of groups (8 MB of float64)


def _median_per_group(group: np.ndarray, values: np.ndarray, n_groups: int,
                      order: np.ndarray | None = None) -> np.ndarray:
    """(n_groups, c) per-channel median of ``values`` (n, c) over rows sharing ``group``.

    The groups go, a block at a time, into rows of a dense array padded with +inf, and
    each row is sorted (numpy's SIMD sort of short rows): 6.4 M observations of 200 k
    groups in 0.4 s instead of 3.3 s for sorting (group, value) keys. ``order``: a stable
    argsort of ``group`` if the caller has one. Groups much larger than the mean, NaN
    or -0.0 (whose order against 0.0 a sort leaves open) take ``_median_by_sorting``."""
    out = np.zeros((n_groups, values.shape[1]))
    if len(group) == 0:
        return out
    counts = np.bincount(group, minlength=n_groups)
    width = int(counts.max())
    if (n_groups * width > 4 * len(group) + _MEDIAN_BLOCK_CELLS
            or not np.all(np.isfinite(values))
            or np.any((values == 0) & np.signbit(values))):
        return _median_by_sorting(group, values, n_groups)
    if order is None:
        order = np.argsort(group, kind="stable")
    grouped = values[order]
    start = np.concatenate(([0], np.cumsum(counts)))
    step = max(1, _MEDIAN_BLOCK_CELLS // width)
    block = np.empty((min(step, n_groups), width))
    for g0 in range(0, n_groups, step):
        g1 = min(n_groups, g0 + step)
        a, b = int(start[g0]), int(start[g1])
        cnt = counts[g0:g1]
        # cell of each observation: its group's row, its place within the group
        cells = (np.repeat(np.arange(g1 - g0) * width - start[g0:g1], cnt)
                 + np.arange(a, b))
        ok = np.flatnonzero(cnt > 0)
        lo = ok * width + (cnt[ok] - 1) // 2
        hi = ok * width + cnt[ok] // 2
        rows = block[:g1 - g0]
        flat = rows.reshape(-1)
        for c in range(values.shape[1]):
            rows.fill(np.inf)
            flat[cells] = grouped[a:b, c]
            rows.sort(axis=1)
            out[g0 + ok, c] = 0.5 * (flat[lo] + flat[hi])
    return out


def _median_by_sorting(group: np.ndarray, values: np.ndarray, n_groups: int) -> np.ndarray:
    """``_median_per_group`` by sorting (group, value) keys, one channel at a time."""
    out = np.zeros((n_groups, values.shape[1]))
    counts = np.bincount(group, minlength=n_groups)
    start = np.concatenate([[0], np.cumsum(counts)[:-1]])
    # sorting complex numbers group + i * value (by real part, then imaginary) gives the
    # values of each group in ascending order, as lexsort((value, group)) does, in about
    # half the time; the order of equal values may differ, which matters only for -0.0
    # next to 0.0, and NaN would sort out of its group: lexsort for those
    by_complex = (n_groups < 2 ** 53 and np.all(np.isfinite(values))
                  and not np.any((values == 0) & np.signbit(values)))
    key = np.empty(len(group), np.complex128)
    key.real = group
    for c in range(values.shape[1]):
        if by_complex:
            key.imag = values[:, c]
            v = np.sort(key).imag
        else:
            v = values[np.lexsort((values[:, c], group)), c]
        lo = start + (counts - 1) // 2
        hi = start + counts // 2
        ok = counts > 0
        out[ok, c] = 0.5 * (v[lo[ok]] + v[hi[ok]])
    return out


def cheapest_photos(costs: sp.csr_matrix) -> np.ndarray:
    """(n_faces,) the photo of lowest stored data cost per triangle (ties: lower photo
    index), -1 where none is stored: the labelling alpha-expansion starts from."""
    return _cheapest(costs)[0]


def _cheapest(costs: sp.csr_matrix) -> tuple[np.ndarray, sp.csr_matrix, np.ndarray]:
    """(cheapest_photos labels, canonical CSR copy of costs, row of each stored entry)."""
    n = costs.shape[0]
    dense_ok = costs.getnnz(axis=1) > 0
    labels = np.full(n, -1, np.int64)
    c = costs.tocsr(copy=True)
    c.sum_duplicates()  # canonical: sorted column indices, one entry per (face, photo)
    row = np.repeat(np.arange(n), np.diff(c.indptr))
    if not dense_ok.any():
        return labels, c, row
    score = INFEASIBLE - c.data  # largest score = cheapest stored (feasible) entry
    if c.nnz == costs.nnz and np.all(score > 0):
        # row-wise argmax of the sparse score (first maximum in column order, as
        # scipy's): the rows' maxima, then the first entry of each row that reaches it
        rmax = np.maximum.reduceat(score, c.indptr[:-1][dense_ok])
        at = np.nonzero(score == np.repeat(rmax, np.diff(c.indptr)[dense_ok]))[0]
        first = np.r_[True, row[at][1:] != row[at][:-1]]
        labels[dense_ok] = c.indices[at[first]]
    else:  # duplicates, or implicit zeros that could win the argmax: leave it to scipy
        s = costs.copy()
        s.data = INFEASIBLE - s.data
        labels[dense_ok] = np.asarray(s[dense_ok].argmax(axis=1)).ravel()
    return labels, c, row


def alpha_expansion(costs: sp.csr_matrix, edges: np.ndarray, smoothness: float,
                    cycles: int = 3) -> tuple[np.ndarray, list[float]]:
    """Minimise the Potts energy by alpha-expansion, at most ``cycles`` passes over the
    labels, ending early after a pass that changes no label (a local minimum: later
    passes would give the same); returns labels (n_faces,) (-1 where no photo is
    feasible) and the energy after each accepted move (non-increasing)."""
    import maxflow

    n, n_labels = costs.shape
    labels, c, row = _cheapest(costs)
    dense_ok = labels >= 0
    if not dense_ok.any():
        return labels, []
    # D(f, l) lookups by key f * n_labels + l (ascending in canonical CSR order)
    key = row * n_labels + c.indices
    by_photo = c.tocsc()

    def unary(label_per_face: np.ndarray) -> np.ndarray:
        """D(f, label_per_face[f]) per face, INFEASIBLE where not stored (or label -1)."""
        out = np.full(n, INFEASIBLE)
        ok = np.nonzero(label_per_face >= 0)[0]
        if len(key) and ok.size:
            q = ok * n_labels + label_per_face[ok]
            pos = np.minimum(np.searchsorted(key, q), len(key) - 1)
            hit = key[pos] == q
            out[ok[hit]] = c.data[pos[hit]]
        out[out == 0] = INFEASIBLE  # stored zero: infeasible
        return out

    def unary_alpha(alpha: int) -> np.ndarray:
        """unary(np.where(dense_ok, alpha, -1)), read from column alpha."""
        out = np.full(n, INFEASIBLE)
        lo, hi = by_photo.indptr[alpha], by_photo.indptr[alpha + 1]
        out[by_photo.indices[lo:hi]] = by_photo.data[lo:hi]
        out[out == 0] = INFEASIBLE
        return out

    a, b = edges[:, 0], edges[:, 1]

    def energy(lab, u):
        """Energy of labelling ``lab`` with unary(lab) = ``u``."""
        return float(u[dense_ok].sum() + smoothness * np.count_nonzero(lab[a] != lab[b]))

    u_cur = unary(labels)
    history = [energy(labels, u_cur)]
    for _ in range(cycles):
        changed = False  # a cycle that changes no label leaves a local minimum: stop
        for alpha in range(n_labels):
            e0 = u_cur
            e1 = unary_alpha(alpha)
            if not np.any(e1 < INFEASIBLE):
                continue
            g = maxflow.Graph[float]()
            nodes = g.add_nodes(n)
            # pairwise Potts, x = 1: switch to alpha
            A = smoothness * (labels[a] != labels[b])
            B = smoothness * (labels[a] != alpha)
            C = smoothness * (alpha != labels[b])
            K = B + C - A  # D = 0
            src = e1.copy()   # cost of x = 1 (sink side)
            snk = e0.copy()   # cost of x = 0 (source side)
            np.add.at(src, a, C - A)
            np.add.at(src, b, -C)
            shift = np.minimum(src, snk)
            src -= np.minimum(shift, 0)
            snk -= np.minimum(shift, 0)
            neg = src < 0
            snk[neg] -= src[neg]
            src[neg] = 0
            neg = snk < 0
            src[neg] -= snk[neg]
            snk[neg] = 0
            g.add_grid_tedges(nodes, src, snk)
            keep = K > 0
            g.add_edges(a[keep], b[keep], K[keep], np.zeros(int(keep.sum())))
            g.maxflow()
            switch = g.get_grid_segments(nodes) & (e1 < INFEASIBLE)
            new = np.where(switch & dense_ok, alpha, labels)
            # unary(new): faces that switched now cost D(f, alpha) = e1
            u_new = np.where(new != labels, e1, u_cur)
            e_new = energy(new, u_new)
            if e_new <= history[-1] + 1e-9:
                changed |= not np.array_equal(new, labels)
                labels, u_cur = new, u_new
                history.append(e_new)
        if not changed:
            break
    return labels, history


def choose_photos(vis: Visibility, cameras: list[Camera], vertices: np.ndarray,
                  faces: np.ndarray, *, mesh: Mesh, gains: np.ndarray,
                  centroid_obs: ColourObservations | None = None, smoothness: float = 1.0):
    """Atlas mode's MRF choice of one photo per triangle: (labels (m,), energies, face
    edges)."""
    if smoothness < 0:
        raise InputError(f"smoothness must be >= 0, got {smoothness}")
    costs = data_costs(vis, centroid_obs, gains, cameras=cameras, vertices=vertices,
                       faces=faces)
    edges = face_adjacency(mesh)
    labels, history = alpha_expansion(costs, edges, smoothness)
    return labels, history, edges


def layout_atlas(vis: Visibility, cameras: list[Camera], vertices: np.ndarray,
                 faces: np.ndarray, *, mesh: Mesh, gains: np.ndarray,
                 centroid_obs: ColourObservations | None = None, page_size: int = 4096,
                 max_texels: float = 64e6, smoothness: float = 1.0,
                 texels_per_pixel: float = 1.0):
    """Choose a photo per triangle, build charts, pack them; returns (PageLayout, charts,
    face uvs (m, 3, 2) glTF convention, NaN where untextured)."""
    labels, history, edges = choose_photos(vis, cameras, vertices, faces, mesh=mesh,
                                           gains=gains, centroid_obs=centroid_obs,
                                           smoothness=smoothness)
    layout, charts, uvs = layout_charts(labels, edges, cameras, vertices, faces,
                                        page_size=page_size, max_texels=max_texels,
                                        texels_per_pixel=texels_per_pixel,
                                        fallback=vis.pixel_counts)
    return layout, charts, uvs, labels, history


def layout_charts(labels: np.ndarray, edges: np.ndarray, cameras: list[Camera],
                  vertices: np.ndarray, faces: np.ndarray, *, page_size: int = 4096,
                  max_texels: float = 64e6, texels_per_pixel: float = 1.0,
                  fallback: sp.spmatrix | None = None, n_fallback: int = 3):
    """Charts of a given photo-per-triangle labelling (-1 = untextured), laid out as their
    projection into their photo and packed; returns (PageLayout, charts, uvs).

    ``fallback`` (n_images, n_faces) pixel counts: texels of a triangle that its own photo
    does not see (hidden there by other geometry) take the best of the ``n_fallback``
    other photos that see the triangle most; None leaves them as holes.
    """
    others = None
    if fallback is not None:
        others = fallback.T.tocsr()
    m = len(faces)
    same = labels[edges[:, 0]] == labels[edges[:, 1]]
    e = edges[same & (labels[edges[:, 0]] >= 0)]
    adj = sp.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(m, m))
    _, comp = connected_components(adj, directed=False)
    textured = np.nonzero(labels >= 0)[0]
    comp_ids, inverse = np.unique(comp[textured], return_inverse=True)
    groups = _split_groups(textured, inverse, len(comp_ids))
    # projections of every corner into the chosen photo (ideal pinhole pixels)
    corner_px = np.zeros((m, 3, 2))
    corner_z = np.zeros((m, 3))
    for i, cam in enumerate(cameras):
        fi = textured[labels[textured] == i]
        if fi.size == 0:
            continue
        xc = cam.pose.transform(vertices[faces[fi]].reshape(-1, 3))
        z = xc[:, 2]
        k = cam.intrinsics
        px = np.stack([k.fx * xc[:, 0] / z + k.cx, k.fy * xc[:, 1] / z + k.cy], 1)
        corner_px[fi] = px.reshape(-1, 3, 2)
        corner_z[fi] = z.reshape(-1, 3)
    total_px = sum(np.prod(np.ptp(corner_px[g].reshape(-1, 2), axis=0) + 1) for g in groups)
    scale = texels_per_pixel * min(1.0, np.sqrt(max_texels / max(total_px, 1.0)))
    dims, origins, scales = [], [], []
    for g in groups:
        p = corner_px[g].reshape(-1, 2)
        lo = p.min(0)
        s = min(scale, (page_size - 2 * PAD - 2) / max(np.ptp(p, axis=0).max(), 1e-9))
        dims.append(np.ceil(np.ptp(p, axis=0) * s).astype(int) + 2 * PAD + 1)
        origins.append(lo)
        scales.append(s)
    uvs = np.full((m, 3, 2), np.nan)
    if not groups:
        return PageLayout([], np.zeros(0, np.int64), np.zeros(0, np.int32),
                          np.zeros((0, 3, 2)), []), [], uvs
    placed, page_sizes = pack_shelves(np.array(dims).reshape(-1, 2), page_size)
    charts, face_l, page_l, texel_l, cand_l, primary_l = [], [], [], [], [], []
    for cid, (g, p, lo, s) in enumerate(zip(groups, placed, origins, scales)):
        photo = int(labels[g[0]])
        texel = (corner_px[g] - lo) * s + PAD + 0.5 + np.array([p.x, p.y])
        pw, ph = page_sizes[p.page]
        uvs[g] = texel / np.array([pw, ph])
        depth = float(corner_z[g].mean())
        gsd = depth / cameras[photo].intrinsics.fx / s
        charts.append(Chart(cid, photo, g, p.page, p.x, p.y, p.width, p.height, gsd,
                            depth / cameras[photo].intrinsics.fx, (photo,)))
        face_l.append(g)
        page_l.append(np.full(len(g), p.page, np.int32))
        texel_l.append(texel)
        for f in g:
            cand = [photo]
            if others is not None:
                row = others.getrow(int(f))
                order = np.argsort(-row.data, kind="stable")
                cand += [int(j) for j in row.indices[order] if j != photo][:n_fallback]
            cand_l.append(tuple(sorted(cand)))
        primary_l.append(np.full(len(g), photo, np.int64))
    if not charts:
        return PageLayout([], np.zeros(0, np.int64), np.zeros(0, np.int32),
                          np.zeros((0, 3, 2)), []), [], uvs
    primary = np.concatenate(primary_l)
    layout = PageLayout(page_sizes, np.concatenate(face_l), np.concatenate(page_l),
                        np.concatenate(texel_l), cand_l, primary, group=primary)
    return layout, charts, uvs


def _split_groups(items: np.ndarray, inverse: np.ndarray, n: int) -> list[np.ndarray]:
    order = np.argsort(inverse, kind="stable")
    bounds = np.searchsorted(inverse[order], np.arange(n + 1))
    return [items[order[bounds[k]:bounds[k + 1]]] for k in range(n)]

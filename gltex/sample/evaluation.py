"""Judge a textured model against the sample scene's held-out ground truth.

For every held-out view: render the model (``gltex.evaluate.render_model``) and the
ground-truth albedo, and compare them on the pixels whose surface point at least one
training photo sees, not hidden by the tree there: a texture cannot be right where no
photo looked, and a point the tree hides in every photo that faces it was never seen.
The *occluder region* is the part of those pixels whose surface point is hidden by the
tree in at least one training photo; PSNR there shows whether the tree was pasted onto
the wall. The *best-3 region* is the harder part of it:
the points that the tree hides in one of the 3 training photos that see them with the
highest effective resolution (fx / depth x cos of the viewing angle, pixels per metre
across the surface), where a blend that trusts its best photos takes the tree.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gltex.evaluate import psnr_after_gain, render_model, ssim
from gltex.texturing.model import TexturedModel
from gltex.zbuffer import LabelDepthRenderer


@dataclass(frozen=True)
class ViewScore:
    name: str
    psnr: float            # dB on pixels seen by some training photo
    ssim: float
    coverage: float        # fraction of those pixels the model textures (not unseen)
    psnr_occluder: float   # dB on the pixels hidden by the tree in some training photo
    psnr_rest: float       # dB on the other seen pixels
    n_seen: int
    n_occluder: int
    psnr_best3: float = float("nan")   # dB on pixels hidden in one of their 3 best photos
    n_best3: int = 0


@dataclass
class SampleVisibility:
    """Per training photo: mesh-only labels and tree pixels, computed once per sample."""

    mesh_labels: list[np.ndarray]
    tree: list[np.ndarray]


def training_visibility(gl, smp) -> SampleVisibility:
    n = smp.mesh.n_faces
    mesh_labels, tree = [], []
    with LabelDepthRenderer(gl, smp.mesh.vertices, smp.mesh.faces, smp.origin) as rend, \
            smp.gt_scene(gl, with_occluder=True) as with_tree:
        for cam in smp.cameras:
            mesh_labels.append(rend.render(cam, with_depth=False).labels)
            lab = with_tree.render(cam, outputs=("labels",)).labels
            tree.append(lab > n)
    return SampleVisibility(mesh_labels, tree)


def view_points(smp, cam, labels, depth):
    """(rows, cols, points (k, 3), face + 1 (k,), normals (k, 3)) of the surface points an
    eval view's pixels show (``labels`` > 0, metric ``depth``)."""
    hit = labels > 0
    rows, cols = np.nonzero(hit)
    pts = cam.unproject(np.stack([cols, rows], 1).astype(np.float64), depth[hit])
    face = labels[hit].astype(np.int64)  # face + 1
    return rows, cols, pts, face, smp.mesh.face_normals[face - 1]


def training_resolutions(smp, train: SampleVisibility, pts, face, normals):
    """Per training photo, (seen (k,) bool, hidden (k,) bool, resolution (k,)): whether it
    sees each surface point (its label buffer shows the point's face), whether the tree
    (occluders) hides it there, and the resolution it offers (fx / depth * cos(viewing
    angle), px per metre; 0 where it does not see the point)."""
    for tcam, lab, tr in zip(smp.cameras, train.mesh_labels, train.tree):
        ix, iy, ok = tcam.pixel_indices(pts, lab.shape)
        vis = np.zeros(len(pts), bool)
        vis[ok] = lab[iy[ok], ix[ok]] == face[ok]
        hidden = np.zeros(len(pts), bool)
        hidden[vis] = tr[iy[vis], ix[vis]]
        to_cam = tcam.center - pts
        dist = np.linalg.norm(to_cam, axis=1)
        z = tcam.pose.transform(pts)[:, 2]
        cos = np.abs(np.einsum("ij,ij->i", to_cam, normals)) / np.maximum(dist, 1e-9)
        yield vis, hidden, np.where(vis, tcam.intrinsics.fx / np.maximum(z, 1e-9) * cos, 0.0)


def _surface_masks(smp, train: SampleVisibility, cam, labels, depth, best: int = 3):
    """(seen_any, tree_any, tree_in_best) masks of the eval view's pixels: the surface
    point is seen, clear of the tree, by some training photo; hidden by the tree in at
    least one photo that
    would see it without the tree, hidden in one of its ``best`` best-resolution photos
    (``training_resolutions``)."""
    rows, cols, pts, face, normals = view_points(smp, cam, labels, depth)
    seen = np.zeros(len(pts), bool)
    treed = np.zeros(len(pts), bool)
    top_res = np.zeros((len(pts), best), np.float32)   # best resolutions so far
    top_tree = np.zeros((len(pts), best), bool)        # ... and whether the tree hid them
    for vis, hidden, res in training_resolutions(smp, train, pts, face, normals):
        seen |= vis & ~hidden
        treed |= hidden
        allr = np.concatenate([top_res, res[:, None].astype(np.float32)], 1)
        allt = np.concatenate([top_tree, hidden[:, None]], 1)
        keep = np.argsort(-allr, axis=1, kind="stable")[:, :best]
        top_res = np.take_along_axis(allr, keep, 1)
        top_tree = np.take_along_axis(allt, keep, 1)
    in_best = (top_tree & (top_res > 0)).any(1)
    out = []
    for vals in (seen, treed, in_best):
        m = np.zeros(labels.shape, bool)
        m[rows, cols] = vals
        out.append(m)
    return tuple(out)


def evaluate_model(gl, smp, model: TexturedModel, train: SampleVisibility | None = None
                   ) -> list[ViewScore]:
    """Scores of ``model`` on every held-out view of the sample ``smp``."""
    train = train or training_visibility(gl, smp)
    scores = []
    for cam in smp.eval_cameras:
        gt = smp.render_gt(gl, cam, outputs=("rgb", "mask", "labels", "depth"))
        out = render_model(gl, model, cam, outputs=("rgb", "mask", "labels"))
        ref = gt.rgb.astype(np.float32) / 255.0
        pred = out.rgb.astype(np.float32) / 255.0
        seen, tree, best3 = _surface_masks(smp, train, cam, gt.labels, gt.depth)
        seen &= gt.mask
        textured = _textured_pixels(model, out.labels) & _seen_texels(gl, model, cam)
        rest = seen & ~tree
        scores.append(ViewScore(
            cam.name, psnr_after_gain(pred, ref, seen), ssim(pred, ref, seen),
            float((seen & textured).sum() / max(seen.sum(), 1)),
            psnr_after_gain(pred, ref, seen & tree), psnr_after_gain(pred, ref, rest),
            int(seen.sum()), int((seen & tree).sum()),
            psnr_after_gain(pred, ref, seen & best3), int((seen & best3).sum())))
    return scores


def _seen_texels(gl, model: TexturedModel, cam) -> np.ndarray:
    """Pixels whose texel is opaque (alpha >= 128: seen or interpolated, not unseen)."""
    from dataclasses import replace

    alpha = [np.repeat(t[..., 3:4], 4, axis=2) for t in model.textures]
    out = render_model(gl, replace(model, textures=alpha), cam, outputs=("rgb",))
    return out.rgb[..., 0] >= 128


def _textured_pixels(model: TexturedModel, labels: np.ndarray) -> np.ndarray:
    """Pixels showing a textured, seen texel (untextured faces and unseen texels excluded)."""
    hit = labels > 0
    face = labels.astype(np.int64) - 1
    ok = np.zeros(labels.shape, bool)
    ok[hit] = model.face_texture[face[hit]] >= 0
    return ok


def summarize(scores: list[ViewScore]) -> dict:
    """Pixel-weighted means over the views."""
    w = np.array([s.n_seen for s in scores], float)
    wo = np.array([s.n_occluder for s in scores], float)
    wb = np.array([s.n_best3 for s in scores], float)

    def mean(vals, weights):
        vals = np.array(vals, float)
        ok = np.isfinite(vals) & (weights > 0)
        return float((vals[ok] * weights[ok]).sum() / weights[ok].sum()) if ok.any() else \
            float("nan")

    return {
        "psnr": mean([s.psnr for s in scores], w),
        "ssim": mean([s.ssim for s in scores], w),
        "coverage": mean([s.coverage for s in scores], w),
        "psnr_occluder": mean([s.psnr_occluder for s in scores], wo),
        "psnr_rest": mean([s.psnr_rest for s in scores], w),
        "psnr_best3": mean([s.psnr_best3 for s in scores], wb),
        "best3_fraction": float(wb.sum() / max(w.sum(), 1)),
        "occluder_fraction": float(wo.sum() / max(w.sum(), 1)),
        "n_views": len(scores),
    }

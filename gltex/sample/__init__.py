"""A deterministic procedural sample scene: building mesh, GT textures, photos, COLMAP.

``generate_sample(out_dir, seed=0, ...)`` writes (all JSON pixel coordinates in the OpenCV
convention, world coordinates absolute, metres, Z up):

    scene.json              manifest: parameters, origin, lenses, per-photo effects, files
    mesh.ply                building + ground, binary PLY, double x y z, fixed face order
    gt/textures/NN_<facade>.png   ground-truth albedo per façade
    gt/facades.json         façade frames: texture mapping of every façade (FacadeFrame)
    gt/face_facade.npy      (m,) int32 façade / GT texture index per mesh face
    gt/face_uv.npy          (m, 3, 2) float32 glTF UVs per face corner into its GT texture
    gt/occluder.ply         the tree in front of the north wall (in the photos only)
    images/IMG_NNNN.jpg     distorted photos with exposure, white balance, vignette, noise
    sparse/                 COLMAP text model: true poses and intrinsics, tie points
    sparse_perturbed/       the same with noisy poses
    gcp.json, lines.json, gps.json   control points, control lines, noisy GPS centres
    eval/                   held-out views: cameras.json, sparse/, EVAL_NNNN.png (pure
                            albedo), EVAL_NNNN_mask.png, EVAL_NNNN_faces.npy (face + 1)

and returns a ``SampleScene`` with the ground truth in memory (``gt_color_at``,
``render_gt``, ``render_clean``). ``load_sample(root)`` reads one back.
"""

from gltex.sample.generate import PRESETS, generate_sample, resolve_parameters
from gltex.sample.scene import FacadeFrame, SampleScene, load_sample

__all__ = ["PRESETS", "FacadeFrame", "SampleScene", "generate_sample", "load_sample",
           "resolve_parameters"]

"""Candidate culling of (photo, triangle) pairs by geometry (seed 000, section 3.3).

A triangle is a candidate for a photo when it faces the camera (half-plane / back-face
test), its viewing angle is at most ``max_angle_deg`` and, when given, its centroid is
within ``max_distance`` of the camera centre. Culling only removes candidates: every
triangle still occludes in the z-buffer.

Viewing angle: the angle between the triangle's outward normal (from its winding) and
the direction from its centroid to the camera centre, degrees, 0 = seen head-on.
"""

from __future__ import annotations


import numpy as np

from gltex.options import CullingOptions


def face_geometry(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray,
                                                                       np.ndarray]:
    """(centroids (m, 3), unit normals (m, 3), areas (m,)) of the triangles, float64."""
    tri = np.asarray(vertices, dtype=np.float64)[np.asarray(faces)]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norm = np.linalg.norm(cross, axis=1)
    normals = cross / np.where(norm > 0, norm, 1.0)[:, None]
    return tri.mean(axis=1), normals, 0.5 * norm


def viewing_angles(center: np.ndarray, centroids: np.ndarray, normals: np.ndarray,
                   two_sided: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(viewing angle in degrees (m,), distance camera-centroid (m,)) for one camera."""
    to_cam = np.asarray(center, dtype=np.float64) - centroids
    dist = np.linalg.norm(to_cam, axis=1)
    cos = np.einsum("ij,ij->i", to_cam, normals) / np.where(dist > 0, dist, 1.0)
    if two_sided:
        cos = np.abs(cos)
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))), dist


def candidate_mask(center: np.ndarray, centroids: np.ndarray, normals: np.ndarray,
                   options: CullingOptions) -> np.ndarray:
    """(m,) bool: triangles that stay candidates for the camera at ``center``."""
    angle, dist = viewing_angles(center, centroids, normals, options.two_sided)
    keep = angle <= options.max_angle_deg
    if options.back_face:
        keep &= angle < 90.0
    if options.max_distance is not None:
        keep &= dist <= options.max_distance
    return keep


def projected_areas(camera, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray,
                                                            np.ndarray]:
    """(signed pixel area (k,), corner pixels (k, 3, 2), corner depths (k, 3)) of world
    triangles (k, 3, 3) in a photo (through its distortion at the corners, unclipped, no
    occlusion). The area is positive for a front-facing triangle (counter-clockwise seen
    from outside: in pixel coordinates, whose y axis points down, its cross product is
    negative)."""
    px, z = camera.project(np.asarray(triangles, dtype=np.float64).reshape(-1, 3))
    px = px.reshape(-1, 3, 2)
    return signed_pixel_areas(px), px, z.reshape(-1, 3)


def signed_pixel_areas(px: np.ndarray) -> np.ndarray:
    """(k,) signed area (pixels^2) of triangles given by their corner pixels (k, 3, 2):
    positive for a front-facing triangle (``projected_areas``)."""
    e1, e2 = px[:, 1] - px[:, 0], px[:, 2] - px[:, 0]
    return -0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])

"""Procedural ground-truth albedo for the sample façades (numpy + cv2, deterministic).

One texture per façade (see ``building.Facade`` for the frame). Texel (row y, col x)
covers façade coordinates ``u = umin + (x + 0.5) * texel``, ``v = vmax - (y + 0.5) * texel``
(metres, v up). Kinds:

    brick       running-bond brick courses (24 x 6.5 cm bricks, 1.1 cm mortar) with per-brick
                colour, surface noise and staining; windows with frames, mullions, sills,
                lintels and reflective glass; doors.
    plaster     ochre render with mottling, a stone plinth, windows and a door.
    roof_tiles  staggered clay tiles with overlap shading, gaps and moss.
    gravel      flat-roof gravel with a concrete coping and a hatch.
    ground      concrete paving (running bond) around the building and a path, grass beyond.

Colours are sRGB-encoded values, the albedo a perfect texture would reproduce.
"""

from __future__ import annotations

import numpy as np

from gltex.sample.building import MAIN, WING, Facade
from gltex.sample.noise import fbm, grain, hash01, smooth_step, value_noise

FLOOR_H = 3.3


def texture_size(facade: Facade, texel: float) -> tuple[int, int]:
    """(width, height) in texels covering the façade's (u, v) extent."""
    umin, umax, vmin, vmax = facade.extent
    return (max(1, int(np.ceil((umax - umin) / texel - 1e-9))),
            max(1, int(np.ceil((vmax - vmin) / texel - 1e-9))))


class _Paint:
    """A texture being painted, addressed in façade metres."""

    def __init__(self, facade: Facade, texel: float, rng: np.random.Generator):
        self.w, self.h = texture_size(facade, texel)
        self.umin, self.vmax, self.texel = facade.extent[0], facade.extent[3], texel
        self.img = np.zeros((self.h, self.w, 3), np.float32)
        self.rng = rng
        self.umin, self.vmax, self.texel = float(self.umin), float(self.vmax), float(texel)
        self.U = (self.umin + (np.arange(self.w) + 0.5) * texel).astype(np.float32)[None, :]
        self.V = (self.vmax - (np.arange(self.h) + 0.5) * texel).astype(np.float32)[:, None]

    def region(self, u0, u1, v0, v1):
        """Slices and local (U, V) grids of the texels whose centres lie in the rectangle."""
        x0 = int(np.clip(np.ceil((u0 - self.umin) / self.texel - 0.5), 0, self.w))
        x1 = int(np.clip(np.ceil((u1 - self.umin) / self.texel - 0.5), 0, self.w))
        y0 = int(np.clip(np.ceil((self.vmax - v1) / self.texel - 0.5), 0, self.h))
        y1 = int(np.clip(np.ceil((self.vmax - v0) / self.texel - 0.5), 0, self.h))
        sl = (slice(y0, y1), slice(x0, x1))
        return sl, self.U[:, x0:x1], self.V[y0:y1, :]

    def fill(self, rect, color, noise=0.0):
        sl, U, V = self.region(*rect)
        shape = (sl[0].stop - sl[0].start, sl[1].stop - sl[1].start)
        if shape[0] <= 0 or shape[1] <= 0:
            return
        c = np.asarray(color, np.float32)[None, None, :]
        n = 1.0 + grain(shape, self.rng, noise)[..., None] if noise else 1.0
        self.img[sl] = c * n

    def scale(self, rect, factor):
        sl, _, _ = self.region(*rect)
        self.img[sl] *= np.float32(factor)

    def noise_px(self, metres: float) -> float:
        return max(1.0, metres / self.texel)


# --- wall materials -------------------------------------------------------------------

def _brick(p: _Paint, seed: int):
    course, pitch, mortar = 0.075, 0.25, 0.011
    U, V = p.U, p.V
    k = np.floor(V / course)
    uu = U + (k % 2) * (pitch / 2)
    b = np.floor(uu / pitch)
    fu, fv = uu - b * pitch, V - k * course
    d = np.minimum(np.minimum(fu, pitch - fu), np.minimum(fv, course - fv))
    cover = np.clip((d - mortar / 2) / p.texel + 0.5, 0.0, 1.0)[..., None]
    r1, r2, r3 = (hash01(k, b, seed=seed + s) for s in (11, 12, 13))
    palette = np.array([[0.56, 0.26, 0.17], [0.62, 0.33, 0.22], [0.47, 0.22, 0.15],
                        [0.66, 0.42, 0.30]], np.float32)
    tone = palette[np.minimum((r1 * 4).astype(np.int32), 3)]
    bright = (0.82 + 0.32 * r2)[..., None] * np.where(r3 < 0.08, 0.7, 1.0)[..., None]
    shape = (p.h, p.w)
    surf = 1.0 + 0.07 * fbm(shape, p.noise_px(0.06), p.rng, 3)[..., None] \
        + grain(shape, p.rng, 0.035)[..., None]
    brick = tone * bright * surf
    mortar_c = np.array([0.72, 0.70, 0.65], np.float32) * (
        1.0 + 0.06 * fbm(shape, p.noise_px(0.03), p.rng, 2)[..., None]
        + grain(shape, p.rng, 0.05)[..., None])
    p.img[:] = cover * brick + (1.0 - cover) * mortar_c
    _weathering(p)


def _plaster(p: _Paint, seed: int, base=(0.86, 0.79, 0.63)):
    shape = (p.h, p.w)
    mott = 0.06 * fbm(shape, p.noise_px(0.4), p.rng, 5) + grain(shape, p.rng, 0.025)
    p.img[:] = np.asarray(base, np.float32) * (1.0 + mott[..., None])
    _weathering(p)
    # stone plinth with joints every 0.9 m
    sl, U, V = p.region(p.umin, p.umin + p.w * p.texel, -1.0, 0.45)
    if sl[0].stop > sl[0].start:
        sh = (sl[0].stop - sl[0].start, sl[1].stop - sl[1].start)
        joint = np.abs(((U + 0.45) % 0.9) - 0.45) < 0.006
        stone = np.array([0.55, 0.55, 0.53], np.float32) * (
            1.0 + 0.08 * value_noise(sh, p.noise_px(0.1), p.rng)[..., None]
            + grain(sh, p.rng, 0.05)[..., None])
        p.img[sl] = np.where(joint[..., None] | (np.abs(V - 0.44) < 0.008)[..., None],
                             0.35, stone)


def _weathering(p: _Paint):
    shape = (p.h, p.w)
    stain = 1.0 + 0.07 * fbm(shape, p.noise_px(1.5), p.rng, 3)
    damp = 1.0 - 0.14 * smooth_step(0.7, 0.0, p.V)
    p.img *= (stain * damp)[..., None]


# --- openings -------------------------------------------------------------------------

def _openings(facade: Facade) -> list[tuple]:
    """(kind, u0, u1, v0, v1) windows/doors of a wall, away from holes and edges."""
    umin, umax, _, vmax = facade.extent
    top = min(vmax, 10.0)  # the wall below the gable
    n_floors = max(1, int((top - 0.95 - 1.35 - 0.3) // FLOOR_H) + 1)
    width = umax - umin
    n_cols = max(1, int((width - 1.2) // 2.7))
    cols = umin + (np.arange(n_cols) + 0.5) * width / n_cols
    door_col = n_cols // 2 if facade.name in ("main_north", "wing_south") else None
    out = []
    for f in range(n_floors):
        for c, uc in enumerate(cols):
            if f == 0 and c == door_col:
                out.append(("door", uc - 0.6, uc + 0.6, 0.0, 2.3))
                continue
            v0 = f * FLOOR_H + 0.95
            rect = ("window", uc - 0.6, uc + 0.6, v0, v0 + 1.35)
            clear = all(rect[2] < h0 - 0.5 or rect[1] > h1 + 0.5 or rect[4] < g0 - 0.4
                        or rect[3] > g1 + 0.4 for (h0, h1, g0, g1) in facade.holes)
            if clear and rect[4] < top - 0.3:
                out.append(rect)
    if vmax > 10.5:  # gable: a small attic window
        uc = 0.5 * (umin + umax)
        out.append(("attic", uc - 0.35, uc + 0.35, 10.7, 11.4))
    return out


def _window(p: _Paint, rect, seed: int, stone_lintel: bool):
    kind, u0, u1, v0, v1 = rect
    r = hash01(int(u0 * 100), int(v0 * 100), seed=seed)
    f = 0.07
    frame = np.array([0.93, 0.93, 0.90] if r < 0.6 else [0.22, 0.30, 0.24], np.float32)
    if kind == "window":
        p.fill((u0 - 0.14, u1 + 0.14, v0 - f - 0.11, v0 - f - 0.07), (0.3, 0.3, 0.3))  # shadow
        p.fill((u0 - 0.14, u1 + 0.14, v0 - f - 0.07, v0 - f), (0.80, 0.78, 0.73), 0.05)  # sill
        if stone_lintel:
            p.fill((u0 - 0.16, u1 + 0.16, v1 + f, v1 + f + 0.16), (0.76, 0.73, 0.66), 0.05)
            p.fill((u0 - 0.16, u1 + 0.16, v1 + f, v1 + f + 0.012), (0.45, 0.44, 0.42))
    p.fill((u0 - f, u1 + f, v0 - f, v1 + f), frame, 0.02)
    sl, U, V = p.region(u0, u1, v0, v1)
    sh = (sl[0].stop - sl[0].start, sl[1].stop - sl[1].start)
    if sh[0] <= 0 or sh[1] <= 0:
        return
    t = (V - v0) / (v1 - v0)
    refl = np.clip(0.25 + 0.55 * t + 0.3 * value_noise(sh, p.noise_px(0.35), p.rng), 0, 1)
    dark = np.array([0.10, 0.13, 0.17], np.float32)
    light = np.array([0.58, 0.66, 0.75], np.float32)
    glass = dark + (light - dark) * refl[..., None]
    streak = ((U * 1.0 + V * 0.7) * 1.9 + r * 7.0) % 1.0
    glass += np.where(streak < 0.12, 0.18, 0.0)[..., None]
    if r > 0.55:  # curtains in the top of the window
        folds = 0.85 + 0.12 * np.sin(U * 40.0 + r * 10)
        cur = (t > 0.72) * np.ones_like(U)
        glass = np.where(cur[..., None] > 0, np.array([0.86, 0.82, 0.74], np.float32)
                         * folds[..., None], glass)
    glass *= np.where(v1 - V < 0.04, 0.55, 1.0)[..., None]  # reveal shadow
    p.img[sl] = glass + grain(sh, p.rng, 0.015)[..., None]
    uc = 0.5 * (u0 + u1)
    p.fill((uc - 0.03, uc + 0.03, v0, v1), frame, 0.02)  # mullion
    vt = v0 + 0.64 * (v1 - v0)
    p.fill((u0, u1, vt - 0.03, vt + 0.03), frame, 0.02)  # transom


def _door(p: _Paint, rect, seed: int):
    _, u0, u1, v0, v1 = rect
    p.fill((u0 - 0.09, u1 + 0.09, v0, v1 + 0.09), (0.80, 0.78, 0.72), 0.04)
    sl, U, V = p.region(u0, u1, v0, v1)
    sh = (sl[0].stop - sl[0].start, sl[1].stop - sl[1].start)
    grain_v = value_noise((sh[0], sh[1]), 1.0, p.rng)  # texel-scale noise, then streaks
    streaks = np.repeat(value_noise((1, sh[1]), p.noise_px(0.01), p.rng), sh[0], 0)
    wood = np.array([0.36, 0.21, 0.11], np.float32) * (1.0 + 0.12 * streaks[..., None]
                                                       + 0.05 * grain_v[..., None])
    p.img[sl] = wood
    for (a, b, c, d) in ((0.12, 0.47, 0.15, 1.05), (0.53, 0.88, 0.15, 1.05),
                         (0.12, 0.47, 1.25, 2.1), (0.53, 0.88, 1.25, 2.1)):
        w = u1 - u0
        p.scale((u0 + a * w, u0 + b * w, v0 + c, v0 + d), 0.78)
        p.scale((u0 + a * w, u0 + b * w, v0 + c, v0 + c + 0.02), 0.6)
    p.fill((u1 - 0.16, u1 - 0.10, 1.0, 1.06), (0.75, 0.7, 0.5))  # handle


def _wall_texture(p: _Paint, facade: Facade, seed: int):
    if facade.kind == "brick":
        _brick(p, seed)
    else:
        base = (0.86, 0.79, 0.63) if facade.name != "wing_east" else (0.84, 0.76, 0.60)
        _plaster(p, seed, base)
    for rect in _openings(facade):
        if rect[0] == "door":
            _door(p, rect, seed)
        else:
            _window(p, rect, seed, stone_lintel=facade.kind == "brick")
    if facade.kind == "brick":  # a cornice band under the eaves
        p.fill((facade.extent[0], facade.extent[1], 9.7, 10.0), (0.78, 0.76, 0.71), 0.04)
        p.fill((facade.extent[0], facade.extent[1], 9.68, 9.7), (0.4, 0.38, 0.36))


# --- roofs and ground -----------------------------------------------------------------

def _roof_tiles(p: _Paint, seed: int):
    row_h, tile_w = 0.32, 0.21
    U, V = p.U, p.V
    k = np.floor(V / row_h)
    uu = U + (k % 2) * tile_w / 2
    b = np.floor(uu / tile_w)
    fu, fv = uu - b * tile_w, V - k * row_h
    r1, r2 = hash01(k, b, seed=seed + 21), hash01(k, b, seed=seed + 22)
    base = np.array([0.60, 0.28, 0.17], np.float32) * (0.82 + 0.3 * r1)[..., None]
    base = np.where((r2 < 0.07)[..., None], base * np.float32(0.7), base)
    shade = 0.72 + 0.28 * np.clip(fv / row_h, 0, 1)            # overlap: darker at the bottom
    shade = np.where(fv < 0.025, 0.45, shade)
    gap = np.clip((np.minimum(fu, tile_w - fu) - 0.006) / p.texel + 0.5, 0.35, 1.0)
    shape = (p.h, p.w)
    surface = 1.0 + grain(shape, p.rng, 0.04) + 0.05 * fbm(shape, p.noise_px(0.08), p.rng, 2)
    img = base * (shade * gap * surface)[..., None]
    moss = smooth_step(0.45, 0.75, fbm(shape, p.noise_px(0.8), p.rng, 4))
    moss_c = np.array([0.32, 0.36, 0.16], np.float32)
    p.img[:] = img * (1 - 0.6 * moss[..., None]) + 0.6 * moss[..., None] * moss_c


def _gravel(p: _Paint, seed: int, facade: Facade):
    shape = (p.h, p.w)
    g = 0.47 * (1.0 + 0.12 * fbm(shape, p.noise_px(0.5), p.rng, 3) + grain(shape, p.rng, 0.16))
    p.img[:] = g[..., None] * np.array([1.0, 0.98, 0.94], np.float32)
    umin, umax, vmin, vmax = facade.extent
    c = 0.28
    for rect in ((umin, umax, vmin, vmin + c), (umin, umax, vmax - c, vmax),
                 (umin, umin + c, vmin, vmax), (umax - c, umax, vmin, vmax)):
        p.fill(rect, (0.74, 0.73, 0.70), 0.04)
    p.fill((4.8, 6.0, 3.0, 4.2), (0.28, 0.28, 0.30), 0.03)   # hatch
    p.fill((4.9, 5.9, 3.1, 4.1), (0.55, 0.56, 0.58), 0.03)


def _ground(p: _Paint, seed: int, facade: Facade):
    """Paving within ~4 m of the footprint and on a path north, grass elsewhere."""
    U, V = p.U, p.V
    bx = np.float32(facade.base[0]) + U  # b-frame x, y
    by = np.float32(facade.base[1]) + V
    shape = (p.h, p.w)
    d = np.full(shape, np.inf, np.float32)
    for x0, x1, y0, y1 in (MAIN, WING):
        dx = np.maximum(np.maximum(x0 - bx, bx - x1), 0.0)
        dy = np.maximum(np.maximum(y0 - by, by - y1), 0.0)
        d = np.minimum(d, np.hypot(dx, dy))
    path = (np.abs(bx - 10.0) < 1.6) & (by > MAIN[3])
    edge = 4.0 + 0.6 * fbm(shape, p.noise_px(1.5), p.rng, 3)
    paved = np.clip((edge - d) / 0.15, 0, 1)
    paved = np.maximum(paved, path.astype(np.float32))
    # paving: 0.3 x 0.6 m slabs in running bond, 1.2 cm joints
    k = np.floor(by / 0.3)
    xx = bx + (k % 2) * 0.3
    b = np.floor(xx / 0.6)
    fu, fv = xx - b * 0.6, by - k * 0.3
    dj = np.minimum(np.minimum(fu, 0.6 - fu), np.minimum(fv, 0.3 - fv))
    slab = np.clip((dj - 0.006) / p.texel + 0.5, 0.0, 1.0)
    r1 = hash01(k, b, seed=seed + 31)
    pave = (0.56 + 0.14 * r1) * (1.0 + 0.06 * fbm(shape, p.noise_px(0.1), p.rng, 2)
                                 + grain(shape, p.rng, 0.05))
    pave = pave * (0.55 + 0.45 * slab)
    pave_c = pave[..., None] * np.array([1.0, 0.97, 0.91], np.float32)
    gfbm = fbm(shape, p.noise_px(2.0), p.rng, 4)
    grass = np.array([0.27, 0.42, 0.15], np.float32) + gfbm[..., None] * np.array(
        [0.08, 0.06, 0.03], np.float32)
    grass = grass * (1.0 + grain(shape, p.rng, 0.14)[..., None])
    dry = smooth_step(0.3, 0.7, fbm(shape, p.noise_px(4.0), p.rng, 2))[..., None]
    grass = grass * (1 - 0.5 * dry) + 0.5 * dry * np.array([0.50, 0.47, 0.25], np.float32)
    p.img[:] = paved[..., None] * pave_c + (1 - paved[..., None]) * grass
    p.img *= (1.0 - 0.25 * np.exp(-d / 0.25))[..., None]  # dirt line along the walls


def facade_texture(facade: Facade, texel: float, seed: int, index: int) -> np.ndarray:
    """(h, w, 3) uint8 albedo of one façade, deterministic in (seed, index)."""
    rng = np.random.default_rng([seed, index, 7])
    p = _Paint(facade, texel, rng)
    s = seed * 1000 + index
    if facade.kind in ("brick", "plaster"):
        _wall_texture(p, facade, s)
    elif facade.kind == "roof_tiles":
        _roof_tiles(p, s)
    elif facade.kind == "gravel":
        _gravel(p, s, facade)
    elif facade.kind == "ground":
        _ground(p, s, facade)
    else:
        raise ValueError(f"unknown façade kind {facade.kind!r}")
    return np.clip(np.rint(p.img * 255.0), 0, 255).astype(np.uint8)


def bark_texture(seed: int, size=(256, 128)) -> np.ndarray:
    """(h, w, 3) uint8 bark: brown with vertical furrows."""
    rng = np.random.default_rng([seed, 901])
    h, w = size
    furrow = np.repeat(value_noise((1, w), 6.0, rng), h, 0) * 0.6 \
        + 0.4 * value_noise((h, w), 12.0, rng)
    img = np.array([0.33, 0.24, 0.16], np.float32) * (
        1.0 + 0.35 * furrow[..., None] + grain((h, w), rng, 0.06)[..., None])
    return np.clip(np.rint(img * 255), 0, 255).astype(np.uint8)


def leaves_texture(seed: int, size=(512, 512)) -> np.ndarray:
    """(h, w, 3) uint8 foliage: green clumps with dark gaps and light leaves."""
    rng = np.random.default_rng([seed, 902])
    h, w = size
    clumps = fbm((h, w), 40.0, rng, 4)
    leaf = value_noise((h, w), 3.0, rng)
    c = np.array([0.18, 0.34, 0.11], np.float32) * (1.0 + 0.35 * clumps[..., None])
    c = np.where((leaf > 0.55)[..., None], c * np.float32(1.35) + np.float32(0.03), c)
    c = np.where((clumps < -0.35)[..., None], c * np.float32(0.45), c)
    return np.clip(np.rint(c * 255), 0, 255).astype(np.uint8)


CAR_PAINT = (0.14, 0.27, 0.55)   # sRGB albedo of the car's body (a blue unlike the walls)
CAR_TEXEL = 0.01                 # metres per texel of the car's textures


def car_textures(seed: int, size=(4.2, 1.8, 1.5)) -> list[np.ndarray]:
    """The car-like box's (h, w, 3) uint8 textures [side, end, top] (texel ``CAR_TEXEL``
    metres; ``size`` = length, width, height in metres). Side: body paint with door seams,
    a window band (glass, pillars), wheels and a dark sill, row 0 at the roof line; end:
    windscreen, lights and a plate; top: paint with a glass roof. Deterministic in seed."""
    rng = np.random.default_rng([seed, 904])
    length, width, height = size
    paint = np.array(CAR_PAINT, np.float32)
    glass = np.array([0.10, 0.13, 0.17], np.float32)

    def canvas(w_m, h_m):
        w, h = round(w_m / CAR_TEXEL), round(h_m / CAR_TEXEL)
        x = ((np.arange(w) + 0.5) * CAR_TEXEL)[None, :].astype(np.float32)
        z = (h_m - (np.arange(h) + 0.5) * CAR_TEXEL)[:, None].astype(np.float32)
        img = np.empty((h, w, 3), np.float32)
        img[:] = paint * (1.0 + 0.06 * value_noise((h, w), 30.0, rng))[..., None]
        return img, x, z

    def put(img, sel, colour):
        img[sel] = colour

    side, x, z = canvas(length, height)
    put(side, np.broadcast_to(z < 0.25, side.shape[:2]), (0.07, 0.07, 0.08))
    win = (z > 0.95) & (z < 1.42) & (x > 1.05) & (x < 3.55)
    shine = (0.10 * np.clip((x - 1.05) / 2.5 - 0.6 * (z - 0.95), 0, 1))[..., None]
    side = np.where(win[..., None], glass + shine, side)
    for xp in (1.05, 2.25, 3.45):  # pillars and door seams below them
        put(side, np.broadcast_to((np.abs(x - xp - 0.05) < 0.05) & (z > 0.95), side.shape[:2]),
            paint * 0.9)
        put(side, np.broadcast_to((np.abs(x - xp - 0.05) < 0.006) & (z > 0.25) & (z < 0.95),
                                  side.shape[:2]), paint * 0.35)
    for xw in (0.85, 3.35):        # wheels: tyre and rim
        r = np.hypot(x - xw, z - 0.33)
        put(side, r < 0.33, (0.05, 0.05, 0.05))
        put(side, r < 0.19, (0.62, 0.63, 0.65))
    for xh in (1.5, 2.7):           # door handles
        put(side, np.broadcast_to((np.abs(x - xh) < 0.08) & (np.abs(z - 0.85) < 0.015),
                                  side.shape[:2]), (0.75, 0.76, 0.78))

    end, x, z = canvas(width, height)
    put(end, np.broadcast_to((z > 0.95) & (z < 1.42) & (x > 0.12) & (x < width - 0.12),
                             end.shape[:2]), glass)
    for xl in (0.25, width - 0.25):  # lights
        put(end, (np.abs(x - xl) < 0.15) & (np.abs(z - 0.75) < 0.07), (0.85, 0.80, 0.55))
    put(end, (np.abs(x - width / 2) < 0.26) & (np.abs(z - 0.45) < 0.06), (0.92, 0.92, 0.90))
    put(end, np.broadcast_to(z < 0.25, end.shape[:2]), (0.07, 0.07, 0.08))

    top, x, y = canvas(length, width)
    put(top, (x > 1.2) & (x < 3.4) & (y > 0.25) & (y < width - 0.25), glass)
    out = []
    for img in (side, end, top):
        img = img * (1.0 + grain(img.shape[:2], rng, 0.03)[..., None])
        out.append(np.clip(np.rint(img * 255), 0, 255).astype(np.uint8))
    return out

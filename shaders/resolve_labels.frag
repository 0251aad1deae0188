#version 430
// Photo-pixel pass after the canvas raster (see gltex/zbuffer/buffers.py):
// each pixel of the distorted photo takes the triangle its own ray hits.
// The ray map gives the canvas position of the pixel's ray; where the 2x2 canvas texels
// around it carry one label, that label is right; near edges the ray is intersected with
// each candidate triangle (and, when none is hit, their edge neighbours) and the nearest
// hit wins. Depth is the exact camera-z of the hit on that triangle's plane.
// Every pixel's label is counted into counts[label] (index 0 = nothing).
// MASK: the photo's mask (gltex/io/masks.py, 0 = ignore): a masked pixel gets label 0 and
// depth 0 before it is counted, so it counts as nothing.
// OCCLUDERS: faces from n_target on are occluders (neighbouring buildings): they hide what
// is behind them, but a pixel whose nearest hit is one gets label 0 and depth 0, as masked.

uniform usampler2D canvas_labels;   // R32UI canvas labels, face + 1
uniform sampler2D canvas_depth;     // R32F canvas depth (identity mode)
uniform sampler2D ray_map;          // RG32F canvas coordinates of each photo pixel's ray
uniform vec4 canvas_k;              // canvas fx, fy, cx, cy
uniform usampler2D photo_mask;      // R8UI photo mask, 0 = ignore the pixel (MASK)
uniform uint n_target;              // faces of the mesh; labels above it are occluders
// Variants are #defines (IDENTITY: the canvas is the photo; ADJACENCY: also test edge
// neighbours; DEPTH: exact depth; COUNTS: atomic counters; MASK: photo mask), not uniforms: a software
// rasteriser runs both sides of a branch for a whole SIMD group, so a runtime switch costs
// as much as the work it skips.

// every face in the camera frame (shaders/camera_faces.comp): tris[3f] = its corner a,
// tris[3f + 1], tris[3f + 2] = its edges b - a, c - a; planes[f] = (n, dot(n, a))
layout(std430, binding = 0) readonly buffer Triangles { vec4 tris[]; };
layout(std430, binding = 2) buffer Counts { uint counts[]; };
layout(std430, binding = 3) readonly buffer Adjacency { int adj[]; };
layout(std430, binding = 4) readonly buffer Planes { vec4 planes[]; };

layout(location = 0) out uint out_label;
layout(location = 1) out float out_depth;

// ray parameter along d (d.z = 1, so t is camera z) of the hit on face f, or -1
// (Moller-Trumbore on the face's corner a and edges e1 = b - a, e2 = c - a)
float hit(uint f, vec3 d) {
    vec3 a = tris[3u * f].xyz;
    vec3 e1 = tris[3u * f + 1u].xyz;
    vec3 e2 = tris[3u * f + 2u].xyz;
    vec3 p = cross(d, e2);
    float det = dot(e1, p);
    if (abs(det) < 1e-20) return -1.0;
    float inv = 1.0 / det;
    vec3 s = -a;
    float u = dot(s, p) * inv;
    vec3 q = cross(s, e1);
    float v = dot(d, q) * inv;
    float t = dot(e2, q) * inv;
    float eps = 1e-6;
    if (u < -eps || v < -eps || u + v > 1.0 + eps || t <= 0.0) return -1.0;
    return t;
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    uint label;
    float depth = 0.0;
#ifdef IDENTITY
    label = texelFetch(canvas_labels, px, 0).r;
    depth = texelFetch(canvas_depth, px, 0).r;
#else
    {
        vec2 m = texelFetch(ray_map, px, 0).rg;
        ivec2 size = textureSize(canvas_labels, 0);
        ivec2 b = clamp(ivec2(floor(m)), ivec2(0), size - 2);
        uint cand[4] = uint[4](texelFetch(canvas_labels, b, 0).r,
                               texelFetch(canvas_labels, b + ivec2(1, 0), 0).r,
                               texelFetch(canvas_labels, b + ivec2(0, 1), 0).r,
                               texelFetch(canvas_labels, b + ivec2(1, 1), 0).r);
        // the nearest texel is one of the four (for any finite m the clamps keep nb - b in
        // {0, 1}^2; the outer clamp only guards the index), so its label comes from cand
        // instead of a fifth fetch: 6 % of the pass at 12 MP on llvmpipe
        ivec2 nb = clamp(ivec2(floor(m + 0.5)), ivec2(0), size - 1);
        ivec2 o = clamp(nb - b, ivec2(0), ivec2(1));
        label = cand[o.x + 2 * o.y];
        vec3 d = vec3((m.x - canvas_k.z) / canvas_k.x, (m.y - canvas_k.w) / canvas_k.y, 1.0);
        bool uniform_block = cand[0] == cand[1] && cand[0] == cand[2] && cand[0] == cand[3];
        if (!uniform_block) {
            float best = 1e30;
            uint found = 0u;
            for (int i = 0; i < 4; ++i) {
                uint l = cand[i];
                if (l == 0u) continue;
                bool seen = false;
                for (int j = 0; j < i; ++j) seen = seen || cand[j] == l;
                if (seen) continue;
                float t = hit(l - 1u, d);
                if (t > 0.0 && t < best) { best = t; found = l; }
            }
#ifdef ADJACENCY
            if (found == 0u) {
                for (int i = 0; i < 4; ++i) {
                    uint l = cand[i];
                    if (l == 0u) continue;
                    for (int e = 0; e < 3; ++e) {
                        int g = adj[3 * int(l - 1u) + e];
                        if (g < 0) continue;
                        float t = hit(uint(g), d);
                        if (t > 0.0 && t < best) { best = t; found = uint(g) + 1u; }
                    }
                }
            }
#endif
            if (found != 0u) label = found;
        }
#ifdef DEPTH
        if (label != 0u) {
            vec4 plane = planes[label - 1u];  // (n, dot(n, a)): shaders/camera_faces.comp
            float den = dot(plane.xyz, d);
            float t = abs(den) > 1e-20 ? plane.w / den : -1.0;
            depth = t > 0.0 ? t : 0.0;
        }
#endif
    }
#endif  // IDENTITY
#ifdef OCCLUDERS
    if (label > n_target) {
        label = 0u;
        depth = 0.0;
    }
#endif
#ifdef MASK
    if (texelFetch(photo_mask, px, 0).r == 0u) {
        label = 0u;
        depth = 0.0;
    }
#endif
#ifdef COUNTS
    atomicAdd(counts[label], 1u);
#endif
    out_label = label;
    out_depth = depth;
}

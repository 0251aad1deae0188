#version 430
// Projective resampling of one texel from every candidate photo (seed 000, 3.4-3.5):
// project the texel's 3D point through each photo's lens distortion, keep it where the
// photo's depth buffer says the point is not hidden, weight by effective resolution,
// viewing angle and distance to the image border, reject samples inconsistent with the
// others (weighted medoid + colour tolerance: a tree in front of a wall in one photo is
// outvoted by the photos that see the wall), and average the inliers.
// MAX_LAYERS and MAX_SAMPLES come as #defines from the Python side.

uniform mat4 view[MAX_LAYERS];        // cam_from_world for origin-relative points
uniform vec4 intr[MAX_LAYERS];        // fx, fy, cx, cy (pixels, OpenCV origin)
uniform vec4 dist_a[MAX_LAYERS];      // k1, k2, p1, p2
uniform vec4 dist_b[MAX_LAYERS];      // k3, k4, k5, k6
uniform vec4 size[MAX_LAYERS];        // photo width, height; r2 max; 1 = panoramic
uniform vec3 center[MAX_LAYERS];      // camera centre minus scene origin
uniform vec3 gain[MAX_LAYERS];        // colour correction multiplied onto the photo
#ifdef PANORAMIC
#include "panoramic.glsl"
uniform Panoramic pano[MAX_LAYERS];   // layers with size.w = 1: panoramic line cameras
#endif
uniform vec2 inv_array_size;          // 1 / (array texture width, height)
uniform float ref_res;                // px per metre that weight 1 stands for
uniform float cos_max_angle;          // cos of the largest viewing angle used
uniform float depth_rel_bias;         // shadow test: hidden if z > d * (1 + rel) + abs
uniform float depth_abs_bias;
uniform float border_px;              // weight ramps from 0 to 1 over this many pixels
uniform float inlier_tol;             // colour distance (0..1 RGB) to the medoid kept
uniform int robust;                   // 0: plain weighted mean
uniform int best_only;                // 1: no blending: the triangle's own photo (v_primary)
                                      // where it sees the texel, else the heaviest sample
uniform sampler2DArray photos;        // RGBA8, row 0 = top; alpha = weight (occluders)
uniform sampler2DArray depths;        // R16F metric depth, 0 = nothing

noperspective in vec3 v_pos;
flat in vec3 v_normal;
flat in uvec2 v_layers;
flat in uint v_primary;
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_info;   // valid/255, inliers/255, 1 = inside, best layer/255

vec2 distort(vec2 xy, vec4 a, vec4 b) {
    float r2 = dot(xy, xy);
    float radial = (1.0 + r2 * (a.x + r2 * (a.y + r2 * b.x)))
                 / (1.0 + r2 * (b.y + r2 * (b.z + r2 * b.w)));
    float x = xy.x, y = xy.y;
    return vec2(x * radial + 2.0 * a.z * x * y + a.w * (r2 + 2.0 * x * x),
                y * radial + a.z * (r2 + 2.0 * y * y) + 2.0 * a.w * x * y);
}

void main() {
    vec3 col[MAX_SAMPLES];
    float wt[MAX_SAMPLES];
    int lay[MAX_SAMPLES];
    int n = 0;
    // the triangle's candidate layers (the same for every fragment of the triangle, so the
    // loop does not diverge): byte i of v_layers, 255 ends the list
    for (int i = 0; i < MAX_SAMPLES; ++i) {
        uint word = i < 4 ? v_layers.x : v_layers.y;
        int k = int((word >> (8u * uint(i % 4))) & 255u);
        if (k == 255) break;
        vec3 xc;   // only xc.z (the depth: camera z, or a panorama's z_L) is used below
        vec2 p;
#ifdef PANORAMIC
        if (size[k].w > 0.5) {   // panoramic line camera (gltex.panoramic): exact, no lens range
            vec3 q = pano_project(pano[k], v_pos);
            if (q.z <= 1e-6) continue;
            p = q.xy;
            xc = vec3(0.0, 0.0, q.z);
        } else
#endif
        {
            xc = (view[k] * vec4(v_pos, 1.0)).xyz;
            if (xc.z <= 1e-6) continue;
            vec2 xy = xc.xy / xc.z;
            if (dot(xy, xy) > size[k].z) continue;      // outside the lens model's range
            p = distort(xy, dist_a[k], dist_b[k]) * intr[k].xy + intr[k].zw;
        }
        vec2 wh = size[k].xy;
        if (p.x < 0.0 || p.y < 0.0 || p.x > wh.x - 1.0 || p.y > wh.y - 1.0) continue;
        vec3 to_cam = center[k] - v_pos;
        float cosang = dot(v_normal, normalize(to_cam));
        if (cosang < cos_max_angle) continue;
        // shadow-map test against the depth buffer interpolated bilinearly at p (1/z is
        // affine on a triangle, so this stays right on surfaces seen at grazing angles;
        // across an occlusion edge the mix is nearer than the far surface, which fails)
        ivec2 p0 = ivec2(floor(p));
        vec2 f = p - vec2(p0);
        ivec2 p1 = min(p0 + 1, ivec2(wh) - 1);
        float d00 = texelFetch(depths, ivec3(p0, k), 0).r;
        float d10 = texelFetch(depths, ivec3(p1.x, p0.y, k), 0).r;
        float d01 = texelFetch(depths, ivec3(p0.x, p1.y, k), 0).r;
        float d11 = texelFetch(depths, ivec3(p1, k), 0).r;
        float dmin = min(min(d00, d10), min(d01, d11));
        float dint = mix(mix(d00, d10, f.x), mix(d01, d11, f.x), f.y);
        bool depth_test = depth_abs_bias < 1e29;  // off only for the benchmark baseline
        if (depth_test && (dmin <= 0.0 || xc.z > dint * (1.0 + depth_rel_bias) + depth_abs_bias))
            continue;
        vec4 ca = texture(photos, vec3((p + 0.5) * inv_array_size, float(k)));
        vec3 c = ca.rgb * gain[k];
        float res = intr[k].x / xc.z / ref_res;
        float edge = min(min(p.x, wh.x - 1.0 - p.x), min(p.y, wh.y - 1.0 - p.y));
        float border = smoothstep(0.0, 1.0, clamp(edge / border_px, 0.0, 1.0));
        col[n] = c;
        // alpha: the photo's soft weight (1 - detected occlusion; 1 without detection)
        wt[n] = max(res * res * cosang * cosang * border * ca.a, 1e-8);
        lay[n] = k;
        ++n;
    }
    if (n == 0) {
        out_color = vec4(0.0);
        out_info = vec4(0.0, 0.0, 1.0, 0.0);
        return;
    }
    // medoid: the sample closest (L1 colour distance) to all others, every photo one vote
    // (a close photo with a tree in front must not outvote the photos that see the wall);
    // near-ties go to the sample with the higher weight
    int best = 0;
    int heaviest = 0;
    float best_cost = 1e30;
    float wmax = 0.0;
    for (int i = 0; i < n; ++i) wmax = max(wmax, wt[i]);
    for (int i = 0; i < n; ++i) {
        if (wt[i] > wt[heaviest]) heaviest = i;
        float cost = 0.0;
        for (int j = 0; j < n; ++j) {
            vec3 d = abs(col[i] - col[j]);
            cost += d.r + d.g + d.b;
        }
        cost -= 0.02 * wt[i] / wmax;
        if (cost < best_cost) { best_cost = cost; best = i; }
    }
    // the triangle's anchor photo (the MRF choice of one consistent photo per triangle),
    // when it sees the texel, is the reference the other samples must agree with, unless
    // fewer samples agree with it than with the medoid (the anchor itself shows an
    // occluder at this texel)
    int anchor = -1;
    for (int i = 0; i < n; ++i)
        if (uint(lay[i]) == v_primary) anchor = i;
    if (anchor >= 0 && anchor != best) {
        int support_anchor = 0, support_medoid = 0;
        for (int i = 0; i < n; ++i) {
            vec3 da = abs(col[i] - col[anchor]);
            vec3 dm = abs(col[i] - col[best]);
            if (max(da.r, max(da.g, da.b)) <= inlier_tol) ++support_anchor;
            if (max(dm.r, max(dm.g, dm.b)) <= inlier_tol) ++support_medoid;
        }
        if (support_anchor >= support_medoid) best = anchor;
    }
    vec3 acc = vec3(0.0);
    float wsum = 0.0;
    int inliers = 0;
    int top = best;
    float top_w = -1.0;
    for (int i = 0; i < n; ++i) {
        vec3 d = abs(col[i] - col[best]);
        bool keep = robust == 0 || max(d.r, max(d.g, d.b)) <= inlier_tol;
        if (keep) {
            acc += wt[i] * col[i];
            wsum += wt[i];
            ++inliers;
            if (wt[i] > top_w) { top_w = wt[i]; top = i; }
        }
    }
    int pick = robust == 0 ? heaviest : top;
    for (int i = 0; i < n; ++i)
        if (uint(lay[i]) == v_primary) pick = i;
    vec3 result = best_only == 1 ? col[pick] : acc / wsum;
    out_color = vec4(clamp(result, 0.0, 1.0), 1.0);
    // alpha of info: 1 when the texel came from the triangle's own photo (or blended)
    bool own = best_only == 0 || v_primary == 255u || uint(lay[pick]) == v_primary;
    out_info = vec4(float(n) / 255.0, float(inliers) / 255.0, 1.0, own ? 1.0 : 0.5);
}

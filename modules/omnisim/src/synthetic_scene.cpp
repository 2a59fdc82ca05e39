// This file is part of the RoboVision project (OpenCV-contrib-style modules).
// Procedural textured box scenes of omni_sim: urban canyon, indoor room, office figure-of-eight.
#include "precomp.hpp"
#include "random_draws.hpp"
#include "urban_loop_route.hpp"
#include <limits>

namespace cv {
namespace omnisim {

namespace {

// Integer hash (a 32-bit mix after Wang / Jenkins) of a lattice cell -> [0, 1).
inline float hash2(int x, int y, unsigned seed) {
    unsigned h = (unsigned)x * 374761393u + (unsigned)y * 668265263u + seed * 2246822519u;
    h = (h ^ (h >> 13)) * 1274126177u;
    h ^= h >> 16;
    return (h & 0xffffff) / 16777216.0f;
}

// floor() without the libm call (no SSE4.1 round instruction in the default x86-64 target).
inline int ifloor(double x) {
    const int i = (int)x;
    return x < i ? i - 1 : i;
}

inline double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

// Smooth value noise in [0, 1).
double valueNoise(double u, double v, unsigned seed) {
    const int iu = ifloor(u), iv = ifloor(v);
    const double fu = iu, fv = iv;
    const double a = fade(u - fu), b = fade(v - fv);
    const double n00 = hash2(iu, iv, seed), n10 = hash2(iu + 1, iv, seed);
    const double n01 = hash2(iu, iv + 1, seed), n11 = hash2(iu + 1, iv + 1, seed);
    return (n00 * (1 - a) + n10 * a) * (1 - b) + (n01 * (1 - a) + n11 * a) * b;
}

// Multi-octave noise centred on 0 (roughly [-0.5, 0.5]); octaves rotated so lattice axes do not line up.
double fbm(double u, double v, double frequency, int octaves, unsigned seed) {
    double sum = 0, amp = 0.5, norm = 0;
    for (int o = 0; o < octaves; ++o) {
        const double c = 0.8, s = 0.6;  // rotate by ~37 degrees per octave
        const double ru = c * u - s * v, rv = s * u + c * v;
        u = ru;
        v = rv;
        sum += amp * (valueNoise(u * frequency, v * frequency, seed + 17 * o) - 0.5);
        norm += amp;
        frequency *= 2.03;
        amp *= 0.5;
    }
    return sum / norm;
}

double bricks(double u, double v, unsigned seed) {
    const double h = 0.08, w = 0.25, mortar = 0.012;
    const int row = ifloor(v / h);
    const double offset = (row & 1) * 0.5 * w + 0.03 * hash2(row, 7, seed);
    const double bu = u + offset;
    const int col = ifloor(bu / w);
    const double fu = bu - col * w, fv = v - row * h;
    if (fu < mortar || fv < mortar) return 0.75 + 0.1 * fbm(u, v, 8, 2, seed);
    return 0.2 + 0.6 * hash2(col, row, seed) + 0.25 * fbm(u, v, 6, 3, seed + 5);
}

double facade(double u, double v, unsigned seed) {
    // Window grid with per-building jittered size; every window its own shade (reflections, blinds).
    const double cellW = 2.6 + 0.8 * hash2(1, 2, seed), cellH = 3.0 + 0.4 * hash2(3, 4, seed);
    const int cx = ifloor(u / cellW), cy = ifloor(v / cellH);
    const double fu = u / cellW - cx, fv = v / cellH - cy;
    const double wall = 0.55 + 0.35 * fbm(u, v, 1.5, 5, seed);
    const double w0 = 0.2 + 0.1 * hash2(5, 6, seed), w1 = 0.8 - 0.1 * hash2(7, 8, seed);
    if (cy >= 1 && fu > w0 && fu < w1 && fv > 0.3 && fv < 0.85) {
        const double shade = hash2(cx, cy, seed + 99);
        return 0.05 + 0.7 * shade * shade + 0.15 * fbm(u, v, 4, 2, seed + 3);
    }
    return wall;
}

double wood(double u, double v, unsigned seed) {
    const double width = 0.15;
    const int plank = ifloor(v / width);
    const double along = u + 1.7 * hash2(plank, 3, seed);
    const int piece = ifloor(along / 1.2);
    if (v - plank * width < 0.006 || along - piece * 1.2 < 0.006) return 0.1;
    return 0.3 + 0.4 * hash2(plank, piece, seed) + 0.3 * fbm(u * 0.2, v * 3, 5, 3, seed + 11);
}

// Checkerboard on the face, squares counted from the box corner lo; the outermost ring of squares is white.
double checker(const SceneBox& b, int axis, double u, double v) {
    const double u0 = axis == 0 ? b.lo[1] : b.lo[0], v0 = axis == 2 ? b.lo[1] : b.lo[2];
    const double u1 = axis == 0 ? b.hi[1] : b.hi[0], v1 = axis == 2 ? b.hi[1] : b.hi[2];
    const double s = b.checkerSize;
    const int i = ifloor((u - u0) / s), j = ifloor((v - v0) / s);
    const int ni = (int)std::floor((u1 - u0) / s + 1e-9), nj = (int)std::floor((v1 - v0) / s + 1e-9);
    if (i <= 0 || j <= 0 || i >= ni - 1 || j >= nj - 1) return 1.0;
    return ((i + j) & 1) ? 1.0 : 0.0;
}

}  // namespace

float SyntheticScene::faceShade(int axis, int sign) {
    // Fixed diffuse light from above and one side, so faces of different orientation differ in brightness.
    if (axis == 2) return sign > 0 ? 1.0f : 0.55f;
    if (axis == 0) return sign > 0 ? 0.85f : 0.7f;
    return sign > 0 ? 0.78f : 0.62f;
}

void SyntheticScene::addBox(const SceneBox& b) {
    for (int k = 0; k < 3; ++k)
        if (!(b.lo[k] < b.hi[k]))
            CV_Error_(Error::StsBadArg,
                      ("SyntheticScene::addBox: lo[%d]=%g must be < hi[%d]=%g", k, b.lo[k], k, b.hi[k]));
    if (!(b.brightness >= 0 && b.brightness <= 1))
        CV_Error_(Error::StsBadArg, ("SyntheticScene::addBox: brightness %g outside [0, 1]", b.brightness));
    boxes_.push_back(b);
}

float SyntheticScene::surface(const SceneBox& b, int axis, const Vec3d& p) const {
    const double u = axis == 0 ? p[1] : p[0], v = axis == 2 ? p[1] : p[2];
    double t = 0;
    switch (b.texture) {
        case Texture::NOISE:
            t = 0.5 + fbm(u, v, 1.2, 6, b.seed + axis);
            break;
        case Texture::BRICKS:
            t = bricks(u, v, b.seed + axis);
            break;
        case Texture::FACADE:
            t = axis == 2 ? 0.5 + 0.3 * fbm(u, v, 0.5, 4, b.seed) : facade(u + v * 0.0, v, b.seed + axis);
            break;
        case Texture::ASPHALT:
            t = 0.5 + 0.6 * fbm(u, v, 0.7, 4, b.seed) + 0.35 * fbm(u, v, 11, 3, b.seed + 1);
            break;
        case Texture::WOOD:
            t = wood(u, v, b.seed + axis);
            break;
        case Texture::CONSTANT:
            t = 0.5;
            break;
        case Texture::CHECKER:
            t = checker(b, axis, u, v);
            break;
    }
    const double value = b.brightness + b.contrast * 2 * (t - 0.5);
    return (float)std::max(0.0, std::min(1.0, value));
}

BoxCandidates SyntheticScene::boxesNear(const Vec3d& p, double range) const {
    std::vector<std::pair<double, int>> near;
    for (size_t i = 0; i < boxes_.size(); ++i) {
        const SceneBox& b = boxes_[i];
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
            const double d = std::max(0.0, std::max(b.lo[k] - p[k], p[k] - b.hi[k]));
            d2 += d * d;
        }
        if (b.inside)
            near.push_back(std::make_pair(0.0, (int)i));
        else if (d2 <= range * range)
            near.push_back(std::make_pair(std::sqrt(d2), (int)i));
    }
    std::sort(near.begin(), near.end());
    BoxCandidates c;
    for (const auto& n : near) {
        c.distance.push_back(n.first);
        c.index.push_back(n.second);
    }
    return c;
}

float SyntheticScene::trace(const Vec3d& o, const Vec3d& d, const BoxCandidates& candidates, double& distance) const {
    double best = std::numeric_limits<double>::infinity();
    int bestBox = -1, bestAxis = 0, bestSign = 1;
    const Vec3d inv(1.0 / d[0], 1.0 / d[1], 1.0 / d[2]);
    for (size_t c = 0; c < candidates.index.size(); ++c) {
        if (candidates.distance[c] >= best) break;  // sorted: no farther box can be nearer than this hit
        const int i = candidates.index[c];
        const SceneBox& b = boxes_[i];
        // Slab test; remember which axis bounds the entry (outside) or exit (room) distance.
        double tmin = -std::numeric_limits<double>::infinity(), tmax = std::numeric_limits<double>::infinity();
        int inAxis = 0, outAxis = 0;
        for (int k = 0; k < 3; ++k) {
            double t0 = (b.lo[k] - o[k]) * inv[k], t1 = (b.hi[k] - o[k]) * inv[k];
            if (t0 > t1) std::swap(t0, t1);
            if (t0 > tmin) {
                tmin = t0;
                inAxis = k;
            }
            if (t1 < tmax) {
                tmax = t1;
                outAxis = k;
            }
        }
        if (tmax < tmin) continue;
        const double t = b.inside ? tmax : tmin;
        if (!(t > 1e-9) || t >= best) continue;
        best = t;
        bestBox = i;
        bestAxis = b.inside ? outAxis : inAxis;
        // Outward normal of the hit face as seen by the ray: opposite to the ray direction on that axis.
        bestSign = d[bestAxis] > 0 ? -1 : 1;
    }
    distance = best;
    if (bestBox < 0) {
        if (!hasSky) return 0.0f;
        // Sky: brighter towards the zenith, with soft clouds.
        const double elevation = std::asin(std::max(-1.0, std::min(1.0, d[2])));
        const double cloud = fbm(d[0] / (d[2] + 0.2), d[1] / (d[2] + 0.2), 1.5, 4, 4242);
        return (float)std::max(0.0, std::min(1.0, 0.7 + 0.2 * elevation + 0.25 * cloud));
    }
    const Vec3d p = o + best * d;
    float value = surface(boxes_[bestBox], bestAxis, p) * faceShade(bestAxis, bestSign);
    if (hasSky) {
        const double haze = 1 - std::exp(-best / 150.0);  // aerial perspective hides far boxes smoothly
        value = (float)(value * (1 - haze) + 0.75 * haze);
    }
    return value;
}

float SyntheticScene::textureAt(const Vec3d& p) const {
    for (const SceneBox& b : boxes_)
        for (int k = 0; k < 3; ++k) {
            if (std::abs(p[k] - b.lo[k]) > 1e-6 && std::abs(p[k] - b.hi[k]) > 1e-6) continue;
            bool onFace = true;
            for (int j = 0; j < 3; ++j)
                if (j != k && (p[j] < b.lo[j] - 1e-6 || p[j] > b.hi[j] + 1e-6)) onFace = false;
            if (onFace) return surface(b, k, p);
        }
    CV_Error_(Error::StsBadArg, ("textureAt: point (%g, %g, %g) is on no box face", p[0], p[1], p[2]));
}

SceneBox SceneBox::make(const Vec3d& lo, const Vec3d& hi, Texture texture, float brightness, float contrast,
                        unsigned seed, bool inside) {
    SceneBox b;
    b.lo = lo;
    b.hi = hi;
    b.texture = texture;
    b.brightness = brightness;
    b.contrast = contrast;
    b.seed = seed;
    b.inside = inside;
    return b;
}

namespace {

SceneBox box(Vec3d lo, Vec3d hi, Texture t, float brightness, float contrast, unsigned seed, bool inside = false) {
    return SceneBox::make(lo, hi, t, brightness, contrast, seed, inside);
}

void buildUrbanCanyon(SyntheticScene& s, RNG& rng) {
    s.hasSky = true;
    s.addBox(box(Vec3d(-600, -600, -1), Vec3d(1000, 600, 0), Texture::ASPHALT, 0.35f, 0.35f, rng.next()));
    for (int side = -1; side <= 1; side += 2) {
        double x = -60;
        while (x < 460) {
            const double width = rng.uniform(8.0, 25.0), depth = rng.uniform(8.0, 15.0),
                         height = rng.uniform(8.0, 35.0);
            const double front = rng.uniform(6.5, 8.0);
            const Texture t = rng.uniform(0, 3) == 0 ? Texture::BRICKS : Texture::FACADE;
            const Vec3d lo(x, side > 0 ? front : -front - depth, 0),
                hi(x + width, side > 0 ? front + depth : -front, height);
            const unsigned seed = rng.next();  // before the brightness: see random_draws.hpp
            s.addBox(box(lo, hi, t, (float)rng.uniform(0.35, 0.65), 0.45f, seed));
            x += width + (rng.uniform(0, 5) == 0 ? rng.uniform(8.0, 12.0) : rng.uniform(0.0, 1.5));  // side streets
        }
    }
    // Buildings across both ends close the canyon.
    s.addBox(box(Vec3d(-90, -40, 0), Vec3d(-70, 40, 30), Texture::FACADE, 0.5f, 0.45f, rng.next()));
    s.addBox(box(Vec3d(470, -40, 0), Vec3d(490, 40, 30), Texture::FACADE, 0.5f, 0.45f, rng.next()));
}

// One city block between the street centrelines [x0, x0 + B] x [y0, y0 + B]: 2 x 2 buildings of random size set
// back 6.5-8 m from each centreline (streets of 13-16 m), facades or bricks, 8-35 m high, narrow gaps between.
void addCityBlock(SyntheticScene& s, RNG& rng, double x0, double y0) {
    const double B = detail::kUrbanBlock;
    const double lo[2] = {x0 + rng.uniform(6.5, 8.0), y0 + rng.uniform(6.5, 8.0)};
    const double hi[2] = {x0 + B - rng.uniform(6.5, 8.0), y0 + B - rng.uniform(6.5, 8.0)};
    const double split[2] = {rng.uniform(0.35, 0.65), rng.uniform(0.35, 0.65)};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            const double gap = rng.uniform(0.0, 1.5);
            const double ax = i ? lo[0] + split[0] * (hi[0] - lo[0]) + gap : lo[0];
            const double bx = i ? hi[0] : lo[0] + split[0] * (hi[0] - lo[0]);
            const double ay = j ? lo[1] + split[1] * (hi[1] - lo[1]) + gap : lo[1];
            const double by = j ? hi[1] : lo[1] + split[1] * (hi[1] - lo[1]);
            const double height = rng.uniform(8.0, 35.0);
            const Texture t = rng.uniform(0, 3) == 0 ? Texture::BRICKS : Texture::FACADE;
            const unsigned seed = rng.next();  // before the brightness: see random_draws.hpp
            s.addBox(box(Vec3d(ax, ay, 0), Vec3d(bx, by, height), t, (float)rng.uniform(0.35, 0.65), 0.45f, seed));
        }
}

// The urban_loop street grid: asphalt, sky, and the blocks of the loop's 4 x 4 grid with one ring of blocks
// around it, so every street of the loop runs between buildings.
void buildStreetGrid(SyntheticScene& s, RNG& rng) {
    s.hasSky = true;
    const double B = detail::kUrbanBlock;
    const int n = detail::kUrbanGridBlocks;
    s.addBox(
        box(Vec3d(-600, -600, -1), Vec3d(n * B + 600, n * B + 600, 0), Texture::ASPHALT, 0.35f, 0.35f, rng.next()));
    for (int i = -1; i <= n; ++i)
        for (int j = -1; j <= n; ++j) addCityBlock(s, rng, i * B, j * B);
}

void buildRoom(SyntheticScene& s, RNG& rng, Vec3d lo, Vec3d hi) {
    // Walls, floor and ceiling: the room box seen from inside (walls textured with noise, floor with planks).
    s.addBox(box(lo, hi, Texture::NOISE, 0.55f, 0.45f, rng.next(), true));
    s.addBox(box(Vec3d(lo[0] + 0.01, lo[1] + 0.01, lo[2]), Vec3d(hi[0] - 0.01, hi[1] - 0.01, lo[2] + 0.005),
                 Texture::WOOD, 0.5f, 0.4f, rng.next()));
}

void addFurniture(SyntheticScene& s, RNG& rng, Vec3d lo, Vec3d hi, int count) {
    // Shelves, cabinets and sofas against the walls (random size and shade).
    for (int i = 0; i < count; ++i) {
        const int wall = rng.uniform(0, 4);
        const double w = rng.uniform(0.6, 1.8), d = rng.uniform(0.4, 0.8), h = rng.uniform(0.5, 2.2);
        Vec3d a, b;
        if (wall < 2) {
            const double x = rng.uniform(lo[0] + 0.2, hi[0] - w - 0.2);
            const double y = wall == 0 ? lo[1] + 0.02 : hi[1] - d - 0.02;
            a = Vec3d(x, y, lo[2]);
            b = Vec3d(x + w, y + d, lo[2] + h);
        } else {
            const double y = rng.uniform(lo[1] + 0.2, hi[1] - w - 0.2);
            const double x = wall == 2 ? lo[0] + 0.02 : hi[0] - d - 0.02;
            a = Vec3d(x, y, lo[2]);
            b = Vec3d(x + d, y + w, lo[2] + h);
        }
        const Texture t = rng.uniform(0, 2) ? Texture::WOOD : Texture::NOISE;
        const unsigned seed = rng.next();  // before the brightness: see random_draws.hpp
        s.addBox(box(a, b, t, (float)rng.uniform(0.25, 0.75), 0.5f, seed));
    }
}

}  // namespace

SyntheticScene SyntheticScene::create(SceneType type, uint64 seed) {
    SyntheticScene s;
    RNG rng(0x9E3779B97F4A7C15ULL ^ (seed * 1000003ULL + (uint64)type));
    if (type == SceneType::URBAN_CANYON) {
        buildUrbanCanyon(s, rng);
    } else if (type == SceneType::URBAN_LOOP) {
        buildStreetGrid(s, rng);
    } else if (type == SceneType::INDOOR) {
        // Circle centre (-1.5, 0), radius 1.5: a table in the middle, furniture along the walls.
        const Vec3d lo(-6, -4.5, 0), hi(3, 4.5, 3);
        buildRoom(s, rng, lo, hi);
        s.addBox(box(Vec3d(-2.0, -0.5, 0), Vec3d(-1.0, 0.5, 0.75), Texture::WOOD, 0.45f, 0.5f, rng.next()));
        addFurniture(s, rng, lo, hi, 8);
    } else {
        // Figure-of-eight crossing at the origin, lobes along x; a pillar in each lobe (office_eight, fast_yaw).
        const Trajectory path = Flight(SceneType::OFFICE_EIGHT).sample(10);
        double xmax = 0, ymax = 0;
        for (const StampedPose& p : path) {
            xmax = std::max(xmax, std::abs(p.position[0]));
            ymax = std::max(ymax, std::abs(p.position[1]));
        }
        const Vec3d lo(-xmax - 2.5, -ymax - 2.5, 0), hi(xmax + 2.5, ymax + 2.5, 3);
        buildRoom(s, rng, lo, hi);
        for (int side = -1; side <= 1; side += 2) {
            const double cx = side * 0.55 * xmax;
            s.addBox(
                box(Vec3d(cx - 0.25, -0.25, 0), Vec3d(cx + 0.25, 0.25, 2.2), Texture::BRICKS, 0.5f, 0.5f, rng.next()));
        }
        addFurniture(s, rng, lo, hi, 10);
    }
    return s;
}

}  // namespace omnisim
}  // namespace cv

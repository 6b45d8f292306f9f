// key_spline.h - asa42 (section 4.2): a key-framed channel between its keys. One code for
// positions, scale factors and floats: V is glm::vec3 or float.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "ase_data.h"

namespace ase {

// Where `tick` lies among the keys (not empty): between key i and key i + 1, at u (0 to 1).
// Before the first key: the first key; after the last: the last key, held.
struct KeySpan {
    std::size_t i = 0;
    double u = 0;
};
template <class Key>
KeySpan SpanAt(const std::vector<Key>& keys, double tick) {
    auto after = std::upper_bound(keys.begin(), keys.end(), tick, [](double t, const Key& key) { return t < key.tick; });
    if (after == keys.begin()) return {};
    std::size_t i = std::size_t(after - keys.begin()) - 1;
    if (after == keys.end()) return {i, 0.0};
    // upper_bound passes keys at equal ticks (the later one wins), so the gap is never 0.
    return {i, (tick - keys[i].tick) / (double(after->tick) - keys[i].tick)};
}

// asa43 (section 4.3): ease. `a` is the leaving key's ease out, `b` the arriving key's ease in: the
// curve's time s starts slow over [0, a), moves at a constant speed, and slows down over (1 - b, 1].
inline double Ease(double u, double a, double b) {
    a = std::clamp(a, 0.0, 1.0), b = std::clamp(b, 0.0, 1.0);
    if (a + b <= 0) return u;
    if (const double sum = a + b; sum > 1) a /= sum, b /= sum;
    const double k = 1 / (2 - a - b);
    if (u < a) return k / a * u * u;
    if (u < 1 - b) return k * (2 * u - a);
    return 1 - k / b * (1 - u) * (1 - u);
}

// asa43: Kochanek-Bartels's tangents of an interior key from its chords: dp from the key before
// (dtp ticks earlier), dn to the key after (dtn ticks later). Tension shortens both, continuity
// makes them differ, bias leans them to one chord; uneven gaps scale each to its own segment.
template <class V>
void KbTangents(const AseTcb& k, const V& dp, const V& dn, double dtp, double dtn, V& in, V& out) {
    const float t = 1 - k.tension, c = k.continuity, b = k.bias;
    const float toOut = dtp + dtn > 0 ? float(2 * dtn / (dtp + dtn)) : 1, toIn = dtp + dtn > 0 ? float(2 * dtp / (dtp + dtn)) : 1;
    out = (t * (1 + c) * (1 + b) / 2 * dp + t * (1 - c) * (1 - b) / 2 * dn) * toOut;
    in = (t * (1 - c) * (1 + b) / 2 * dp + t * (1 + c) * (1 - b) / 2 * dn) * toIn;
}

// asa43: a TCB segment i -> i + 1 as a cubic Hermite in the eased time s: the out tangent of key i,
// the in tangent of key i + 1 (an end key's from its one chord and its neighbour's tangent).
template <class V, class Key, class Value>
V TcbAt(const std::vector<Key>& keys, const std::vector<AseKeyShape<V>>& shape, std::size_t i, double u, Value value) {
    const std::size_t n = keys.size() - 1;
    auto v = [&](std::size_t j) { return V(value(keys[j])); };
    auto dt = [&](std::size_t j) { return double(keys[j + 1].tick) - keys[j].tick; };
    auto interior = [&](std::size_t j, V& in, V& out) { KbTangents(shape[j].tcb, v(j) - v(j - 1), v(j + 1) - v(j), dt(j - 1), dt(j), in, out); };
    V in{}, out{}, inOf1{}, outOfLast{}, unused{};
    if (i > 0) interior(i, unused, out);
    else if (n == 1) out = (1 - shape[0].tcb.tension) * (v(1) - v(0));
    else interior(1, inOf1, unused), out = (1 - shape[0].tcb.tension) * (1.5f * (v(1) - v(0)) - 0.5f * inOf1);
    if (i + 1 < n) interior(i + 1, in, unused);
    else if (n == 1) in = (1 - shape[n].tcb.tension) * (v(n) - v(n - 1));
    else interior(n - 1, unused, outOfLast), in = (1 - shape[n].tcb.tension) * (1.5f * (v(n) - v(n - 1)) - 0.5f * outOfLast);
    const float s = float(Ease(u, shape[i].tcb.easeOut, shape[i + 1].tcb.easeIn)), s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * v(i) + (s3 - 2 * s2 + s) * out + (-2 * s3 + 3 * s2) * v(i + 1) + (s3 - s2) * in;
}

inline bool Finite(float x) { return std::isfinite(x); }
inline bool Finite(const glm::vec3& v) { return Finite(v.x) && Finite(v.y) && Finite(v.z); }

// Linear: v_i + (v_i+1 - v_i) u. Bezier: the file's tangents are units a tick (`in` points back
// from its key), so a third of the segment along them gives the inner control points P1 and P2.
template <class V, class Key, class Value>
V SplineAt(KeyKind kind, const std::vector<Key>& keys, const std::vector<AseKeyShape<V>>& shape, KeySpan span, Value value) {
    const std::size_t i = span.i;
    const V a = value(keys[i]);
    if (span.u <= 0 || i + 1 >= keys.size()) return a;  // at a key: exactly the key
    const V b = value(keys[i + 1]);
    if (kind == KeyKind::kTcb && shape.size() == keys.size())  // asa43
        if (const V curve = TcbAt(keys, shape, i, span.u, value); Finite(curve)) return curve;
    const float u = float(span.u), w = 1 - u;
    if (kind == KeyKind::kBezier && shape.size() == keys.size()) {
        const float third = float((double(keys[i + 1].tick) - keys[i].tick) / 3);
        const V p1 = a + shape[i].out * third, p2 = b + shape[i + 1].in * third;
        if (const V curve = w * w * w * a + 3 * u * w * w * p1 + 3 * u * u * w * p2 + u * u * u * b; Finite(curve)) return curve;
    }
    return a * w + b * u;  // linear (also a curve whose control points are beyond the float range)
}

}  // namespace ase

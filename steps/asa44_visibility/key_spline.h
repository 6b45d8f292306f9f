// key_spline.h - asa42 (section 4.2): a key-framed channel between its keys. One code for
// positions, scale factors and floats: V is glm::vec3 or float.
#pragma once

#include <algorithm>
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

// Linear: v_i + (v_i+1 - v_i) u. Bezier: the file's tangents are units a tick (`in` points back
// from its key), so a third of the segment along them gives the inner control points P1 and P2.
template <class V, class Key, class Value>
V SplineAt(KeyKind kind, const std::vector<Key>& keys, const std::vector<AseKeyShape<V>>& shape, KeySpan span, Value value) {
    const std::size_t i = span.i;
    const V a = value(keys[i]);
    if (span.u <= 0 || i + 1 >= keys.size()) return a;  // at a key: exactly the key
    const V b = value(keys[i + 1]);
    const float u = float(span.u), w = 1 - u;
    if (kind == KeyKind::kBezier && shape.size() == keys.size()) {
        const float third = float((double(keys[i + 1].tick) - keys[i].tick) / 3);
        const V p1 = a + shape[i].out * third, p2 = b + shape[i + 1].in * third;
        return w * w * w * a + 3 * u * w * w * p1 + 3 * u * u * w * p2 + u * u * u * b;
    }
    return a + (b - a) * u;
}

}  // namespace ase

// visibility.cpp - asa44: the visibility track evaluated. Sampled keys are joined by straight
// lines; Bezier keys by Max's cubic: at the key k its value, leaving it with the slope outTangent
// and arriving at the next with the slope -inTangent (Max writes the in tangent pointing back in
// time: a smooth key has inTangent = -outTangent). Before the first key and after the last the
// value holds.
#include "visibility.h"

#include <algorithm>

namespace ase {

float VisibilityAt(const AseVisibility& track, double tick) {
    const std::vector<AseVisibilityKey>& keys = track.keys;
    if (keys.empty()) return 1.0f;
    auto next = std::upper_bound(keys.begin(), keys.end(), tick,
                                 [](double t, const AseVisibilityKey& key) { return t < key.tick; });
    double value;
    if (next == keys.begin()) {
        value = keys.front().value;
    } else if (next == keys.end()) {
        value = keys.back().value;
    } else {
        const AseVisibilityKey& a = *(next - 1);
        const AseVisibilityKey& b = *next;
        double span = double(b.tick) - a.tick, s = (tick - a.tick) / span;
        if (!track.bezier) {
            value = a.value + (double(b.value) - a.value) * s;
        } else {  // cubic Hermite: values a and b, slopes (in value a tick) times the span
            double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
            double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
            value = h00 * a.value + h10 * span * a.outTangent + h01 * b.value + h11 * span * -double(b.inTangent);
        }
    }
    return float(std::clamp(value, 0.0, 1.0));
}

void NodeVisibilities(const AseFile& file, double tick, std::vector<float>& visibility) {
    visibility.resize(file.nodes.size());
    for (size_t i = 0; i < file.nodes.size(); ++i) {
        const AseNode& node = file.nodes[i];
        float inherited = node.parent >= 0 && size_t(node.parent) < i ? visibility[size_t(node.parent)] : 1.0f;
        visibility[i] = inherited * VisibilityAt(node.visibility, tick);
    }
}

}  // namespace ase

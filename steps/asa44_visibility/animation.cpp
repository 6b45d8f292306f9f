#include "animation.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "key_spline.h"

namespace ase {
namespace {

// asa26 (section 2.5): the two keys around `tick` and how far it is from the first to the
// second (0 to 1). Before the first key: nullptr (the static value holds); after
// the last: that key, held. The exporter samples every `step` ticks but leaves out
// samples that did not change, so a gap longer than the step means the value was
// held: it stays at the earlier key until one step before the later one, and only
// then moves.
template <class Key>
struct Bracket {
    const Key* from = nullptr;
    const Key* to = nullptr;
    double t = 0;
};

template <class Key>
Bracket<Key> KeysAround(const std::vector<Key>& keys, int step, double tick) {
    Bracket<Key> b;
    auto after = std::upper_bound(keys.begin(), keys.end(), tick, [](double t, const Key& key) { return t < key.tick; });
    if (after == keys.begin()) return b;
    b.from = b.to = &*(after - 1);
    if (after == keys.end()) return b;
    b.to = &*after;
    // Ticks are any int the file wrote: their difference is taken in 64 bits.
    step = int(std::min<long long>(step, (long long)b.to->tick - b.from->tick));
    double moveStart = double(b.to->tick) - step;
    b.t = tick <= moveStart ? 0.0 : (tick - moveStart) / step;
    return b;
}

// The shortest gap between two samples of a track.
template <class Key>
int SamplingStep(const std::vector<Key>& keys) {
    int step = 1 << 30;
    for (size_t i = 1; i < keys.size(); ++i)
        step = int(std::min<long long>(step, std::max<long long>((long long)keys[i].tick - keys[i - 1].tick, 1)));
    return step;
}

// Slerp along the shorter arc: q and -q are the same rotation, so turn the second
// key to the same side as the first before blending.
glm::quat Slerp(const glm::quat& from, glm::quat to, double t) {
    if (t <= 0) return from;  // at a sample: exactly the sample
    if (glm::dot(from, to) < 0) to = -to;
    return glm::normalize(glm::slerp(from, to, float(t)));
}

// A scale along turned axes: turn to the axes, scale, turn back.
glm::mat4 ScaleMatrix(const glm::vec3& scale, const glm::quat& axes) {
    glm::mat4 turn = glm::mat4_cast(axes);
    return turn * glm::scale(glm::mat4(1.0f), scale) * glm::transpose(turn);
}

// asa42 (section 4.2): a key-framed channel at `tick` (the reader gives one at least a key).
// Rotations and scale axes: slerp between the keys (Max writes no rotation tangents).
glm::vec3 KeyedPosition(const AseTrack& track, double tick) {
    return SplineAt(track.positionKind, track.position, track.positionShape, SpanAt(track.position, tick),
                    [](const AsePosKey& key) { return key.position; });
}
// asa43 (section 4.3): log and exp of unit quaternions: the axis times the half angle, and back.
glm::vec3 LogOf(const glm::quat& q) {
    glm::vec3 v(q.x, q.y, q.z);
    float sine = glm::length(v);
    return sine < 1e-12f ? glm::vec3(0) : v / sine * std::atan2(sine, q.w);
}
glm::quat ExpOf(const glm::vec3& v) {
    float half = glm::length(v);
    if (half < 1e-12f) return glm::quat(1, 0, 0, 0);
    glm::vec3 axis = v / half * std::sin(half);
    return glm::quat(std::cos(half), axis.x, axis.y, axis.z);
}

// asa43: TCB rotations, Shoemake's squad with Kochanek-Bartels's weights on the keys' log chords.
// Key j's inner point on its outgoing (a) or incoming (b) side; each key is on its neighbour's side.
glm::quat InnerPoint(const std::vector<AseRotKey>& keys, const std::vector<AseTcb>& tcb, std::size_t j, bool outgoing) {
    const std::size_t n = keys.size() - 1;
    auto chord = [&](std::size_t k) { return LogOf(glm::inverse(keys[k].rotation) * keys[k + 1].rotation); };
    if (j == 0) return keys[0].rotation * ExpOf(-tcb[0].tension * chord(0) / 2.0f);
    if (j == n) return keys[n].rotation * ExpOf(tcb[n].tension * chord(n - 1) / 2.0f);
    glm::vec3 in, out, gp = chord(j - 1), gn = chord(j);
    KbTangents(tcb[j], gp, gn, double(keys[j].tick) - keys[j - 1].tick, double(keys[j + 1].tick) - keys[j].tick, in, out);
    return keys[j].rotation * ExpOf(outgoing ? (out - gn) / 2.0f : (gp - in) / 2.0f);
}

glm::quat KeyedRotation(const AseTrack& track, double tick) {
    KeySpan span = SpanAt(track.rotation, tick);
    const std::vector<AseRotKey>& keys = track.rotation;
    if (span.u <= 0) return keys[span.i].rotation;
    if (track.rotationKind == KeyKind::kTcb && track.rotationTcb.size() == keys.size()) {
        const std::size_t i = span.i;
        const std::vector<AseTcb>& tcb = track.rotationTcb;
        float s = float(Ease(span.u, tcb[i].easeOut, tcb[i + 1].easeIn));
        glm::quat outer = glm::mix(keys[i].rotation, keys[i + 1].rotation, s);  // glm::mix: slerp with no flip
        glm::quat inner = glm::mix(InnerPoint(keys, tcb, i, true), InnerPoint(keys, tcb, i + 1, false), s);
        return glm::normalize(glm::mix(outer, inner, 2 * s * (1 - s)));
    }
    return Slerp(keys[span.i].rotation, keys[span.i + 1].rotation, span.u);
}
AseScaleKey KeyedScale(const AseTrack& track, double tick) {
    KeySpan span = SpanAt(track.scale, tick);
    const std::vector<AseScaleKey>& keys = track.scale;
    glm::vec3 factors = SplineAt(track.scaleKind, keys, track.scaleShape, span, [](const AseScaleKey& key) { return key.scale; });
    if (span.u <= 0) return {0, factors, keys[span.i].axes};
    return {0, factors, Slerp(keys[span.i].axes, keys[span.i + 1].axes, span.u)};
}

}  // namespace

// asa42: a float track at `tick`: its samples as asa26 plays them, or its keys. No keys: 1 (Max's
// default visibility).
float FloatAt(const AseFloatTrack& track, double tick) {
    if (track.keys.empty()) return 1.0f;
    if (track.kind != KeyKind::kSampled)
        return SplineAt(track.kind, track.keys, track.shape, SpanAt(track.keys, tick), [](const AseFloatKey& key) { return key.value; });
    Bracket<AseFloatKey> b = KeysAround(track.keys, SamplingStep(track.keys), tick);
    if (!b.from) return track.keys.front().value;
    return float(b.from->value * (1 - b.t) + b.to->value * b.t);
}

LocalParts RestOf(const AseNode& node) {
    const glm::mat4& local = node.tmLocal;
    LocalParts parts;
    parts.position = glm::vec3(local[3]);
    // In double: the length of an axis like (1, 3e30, 0) overflows a float on the way
    // (its square), and the rotation would come out NaN.
    glm::dmat3 m{glm::mat3(local)};
    double mirror = glm::determinant(m) < 0 ? -1.0 : 1.0;
    glm::dvec3 scale = mirror * glm::dvec3(glm::length(m[0]), glm::length(m[1]), glm::length(m[2]));
    parts.scale = glm::vec3(scale);
    glm::dmat3 rotation(m[0] / scale.x, m[1] / scale.y, m[2] / scale.z);
    parts.rotation = glm::quat(glm::normalize(glm::quat_cast(rotation)));
    parts.positionStep = SamplingStep(node.track.position);
    parts.rotationStep = SamplingStep(node.track.rotation);
    parts.scaleStep = SamplingStep(node.track.scale);
    return parts;
}

glm::mat4 LocalAt(const AseNode& node, const LocalParts& rest, double tick) {
    if (node.track.Empty()) return node.tmLocal;  // not animated: exactly as the file says
    const AseTrack& track = node.track;

    // asa42 (section 4.2): each channel by its own kind, so one node may mix samples and keys.
    glm::vec3 position = rest.position;
    if (track.positionKind != KeyKind::kSampled) position = KeyedPosition(track, tick);
    else if (auto b = KeysAround(track.position, rest.positionStep, tick); b.from)
        position = glm::mix(b.from->position, b.to->position, float(b.t));

    glm::quat rotation = rest.rotation;
    if (track.rotationKind != KeyKind::kSampled) rotation = KeyedRotation(track, tick);
    else if (auto b = KeysAround(track.rotation, rest.rotationStep, tick); b.from) rotation = Slerp(b.from->rotation, b.to->rotation, b.t);

    glm::mat4 scale = ScaleMatrix(rest.scale, glm::quat(1, 0, 0, 0));
    if (track.scaleKind != KeyKind::kSampled) {
        AseScaleKey keyed = KeyedScale(track, tick);
        scale = ScaleMatrix((rest.scale.x < 0 ? -1.0f : 1.0f) * keyed.scale, keyed.axes);
    } else if (auto b = KeysAround(track.scale, rest.scaleStep, tick); b.from) {
        float mirror = rest.scale.x < 0 ? -1.0f : 1.0f;
        glm::vec3 factors = glm::mix(b.from->scale, b.to->scale, float(b.t));
        scale = ScaleMatrix(mirror * factors, Slerp(b.from->axes, b.to->axes, b.t));
    }
    // Scale, then rotation, then translation.
    return glm::translate(glm::mat4(1.0f), position) * glm::mat4_cast(rotation) * scale;
}

Animator::Animator(const AseFile& file) : worlds_(file.nodes.size(), glm::mat4(1.0f)) {
    rest_.reserve(file.nodes.size());
    for (const AseNode& node : file.nodes) rest_.push_back(RestOf(node));
}

void Animator::Evaluate(const AseFile& file, double tick) { EvaluateInto(file, tick, worlds_.data()); }

void Animator::EvaluateInto(const AseFile& file, double tick, glm::mat4* worlds) const {
    for (size_t i = 0; i < file.nodes.size(); ++i) {
        const AseNode& node = file.nodes[i];
        glm::mat4 local = LocalAt(node, rest_[i], tick);
        worlds[i] = node.parent >= 0 ? worlds[size_t(node.parent)] * local : local;  // the parent is done already
    }
}

int CheckAgainstFile(const AseFile& file, std::FILE* out) {
    constexpr double kTolerance = 2e-3;
    const double tick = file.scene.TickAtFrame(file.scene.firstFrame);
    Animator animator(file);
    animator.Evaluate(file, tick);

    // The model's size: the diagonal of the box around its vertices (or its nodes).
    glm::vec3 boxMin(1e30f), boxMax(-1e30f);
    for (const AseMesh& mesh : file.geometries)
        for (const AseVertex& v : mesh.worldVertices) {
            boxMin = glm::min(boxMin, glm::vec3(v.x, v.y, v.z));
            boxMax = glm::max(boxMax, glm::vec3(v.x, v.y, v.z));
        }
    for (const AseNode& node : file.nodes) {
        boxMin = glm::min(boxMin, glm::vec3(node.tmWorld[3]));
        boxMax = glm::max(boxMax, glm::vec3(node.tmWorld[3]));
    }
    double size = std::max(double(glm::length(boxMax - boxMin)), 1e-6);

    double maxLocal = 0, maxVertex = 0;
    bool ok = true;
    for (const AseNode& node : file.nodes) {
        if (node.track.Empty()) continue;
        glm::mat4 fromTracks = LocalAt(node, RestOf(node), tick);
        double error = 0;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) error = std::max(error, double(std::abs(fromTracks[c][r] - node.tmLocal[c][r])));
        error = std::max(error, double(glm::length(glm::vec3(fromTracks[3] - node.tmLocal[3]))) / size);
        maxLocal = std::max(maxLocal, error);
        if (error > kTolerance) {
            std::fprintf(out, "%s\tlocal\t%.6f\n", node.name.c_str(), error);
            ok = false;
        }
    }
    for (const AseMesh& mesh : file.geometries) {
        const glm::mat4& world = animator.Worlds()[size_t(mesh.node)];
        double error = 0;
        for (size_t i = 0; i < mesh.vertices.size(); ++i) {
            const AseVertex& local = mesh.vertices[i];
            const AseVertex& written = mesh.worldVertices[i];
            glm::vec3 moved(world * glm::vec4(local.x, local.y, local.z, 1.0f));
            error = std::max(error, double(glm::length(moved - glm::vec3(written.x, written.y, written.z))) / size);
        }
        maxVertex = std::max(maxVertex, error);
        if (error > kTolerance) {
            std::fprintf(out, "%s\tvertex\t%.6f\n", mesh.nodeName.c_str(), error);
            ok = false;
        }
    }
    std::fprintf(out, "max-error %.6f %.6f\n", maxLocal, maxVertex);
    return ok ? 0 : 1;
}

void PrintWorlds(const AseFile& file, double frame, std::FILE* out) {
    Animator animator(file);
    animator.Evaluate(file, file.scene.TickAtFrame(frame));
    for (size_t i = 0; i < file.nodes.size(); ++i) {
        std::fprintf(out, "%s", file.nodes[i].name.c_str());
        const glm::mat4& m = animator.Worlds()[i];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) std::fprintf(out, "\t%.6f", m[c][r]);
        std::fprintf(out, "\n");
    }
}

}  // namespace ase

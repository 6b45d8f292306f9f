// ase_keys.cpp - asa42 (section 4.2): key-framed controllers. With "Force Sample" off, Max's exporter
// writes a channel's keys instead of samples: *CONTROL_POS_LINEAR { *CONTROL_POS_KEY tick x y z ... },
// *CONTROL_POS_BEZIER { *CONTROL_BEZIER_POS_KEY tick x y z  in  out  flags ... }, and so on.
#include "ase_parser.h"

#include <algorithm>

#include "common/error.h"

namespace ase {
namespace {

// A controller block, its channel's kind and the key of its key lines.
struct Controller {
    const char* block;
    KeyKind kind;
    const char* key;
};
constexpr Controller kPosition[] = {{"*CONTROL_POS_LINEAR", KeyKind::kLinear, "*CONTROL_POS_KEY"},
                                    {"*CONTROL_POS_BEZIER", KeyKind::kBezier, "*CONTROL_BEZIER_POS_KEY"},
                                    {"*CONTROL_POS_TCB", KeyKind::kTcb, "*CONTROL_TCB_POS_KEY"}};  // asa43
// Max writes no tangents for a Bezier rotation: its keys are read and played as linear ones.
constexpr Controller kRotation[] = {{"*CONTROL_ROT_LINEAR", KeyKind::kLinear, "*CONTROL_ROT_KEY"},
                                    {"*CONTROL_ROT_BEZIER", KeyKind::kBezier, "*CONTROL_ROT_KEY"},
                                    {"*CONTROL_ROT_TCB", KeyKind::kTcb, "*CONTROL_TCB_ROT_KEY"}};
constexpr Controller kScale[] = {{"*CONTROL_SCALE_LINEAR", KeyKind::kLinear, "*CONTROL_SCALE_KEY"},
                                 {"*CONTROL_SCALE_BEZIER", KeyKind::kBezier, "*CONTROL_BEZIER_SCALE_KEY"},
                                 {"*CONTROL_SCALE_TCB", KeyKind::kTcb, "*CONTROL_TCB_SCALE_KEY"}};
constexpr Controller kFloat[] = {{"*CONTROL_FLOAT_TRACK", KeyKind::kSampled, "*CONTROL_FLOAT_SAMPLE"},
                                 {"*CONTROL_FLOAT_LINEAR", KeyKind::kLinear, "*CONTROL_FLOAT_KEY"},
                                 {"*CONTROL_FLOAT_BEZIER", KeyKind::kBezier, "*CONTROL_BEZIER_FLOAT_KEY"},
                                 {"*CONTROL_FLOAT_TCB", KeyKind::kTcb, "*CONTROL_TCB_FLOAT_KEY"}};

template <size_t N>
const Controller* Opened(const std::string& line, const Controller (&table)[N]) {
    for (const Controller& controller : table)
        if (KeyIs(line, controller.block)) return &controller;
    return nullptr;
}

// A channel read anew: the later block wins; a block without keys leaves the static value.
template <class Keys, class Shapes>
void Restart(KeyKind& kind, KeyKind read, Keys& keys, Shapes& shapes) {
    kind = read;
    keys.clear();
    shapes.clear();
}
template <class Keys>
void KeepKind(KeyKind& kind, const Keys& keys) {
    if (keys.empty()) kind = KeyKind::kSampled;
}

}  // namespace

// Each line `key` of the block just opened, its tick read (ticks must not go back), the rest by `read`.
void AseParser::ReadKeyLines(const char* key, const std::function<void(int, ValueScanner&)>& read) {
    int depth = reader_.Depth();
    std::string line;
    int tick = 0;
    bool first = true;
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, key)) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        tick = ReadTick(values, tick, first);
        first = false;
        read(tick, values);
    }
}

// asa43: a TCB key's five numbers after its value. Max writes tension, continuity and bias from -1
// to 1 and the eases from 0 to 1; a number outside is a warning, and clamped.
AseTcb AseParser::ReadTcb(ValueScanner& values) {
    AseTcb tcb;
    struct {
        float* to;
        const char* what;
        float low;
    } fields[] = {{&tcb.tension, "tension", -1}, {&tcb.continuity, "continuity", -1}, {&tcb.bias, "bias", -1},
                  {&tcb.easeIn, "ease in", 0}, {&tcb.easeOut, "ease out", 0}};
    for (const auto& field : fields) {
        float value = values.Float(field.what);
        *field.to = std::clamp(value, field.low, 1.0f);
        if (*field.to != value)
            Warn(reader_.Path(), reader_.Line(), std::string(field.what) + " " + std::to_string(value) + " is outside " +
                                                     (field.low < 0 ? "-1" : "0") + " to 1; read as " + std::to_string(*field.to));
    }
    return tcb;
}

// A Bezier key's tangents after its value: in, out (x, z, y like positions), then flags (read, ignored).
// asa43: a TCB key's parameters.
AseKeyShape<glm::vec3> AseParser::ReadShape(ValueScanner& values, KeyKind kind) {
    AseKeyShape<glm::vec3> shape;
    if (kind == KeyKind::kTcb) shape.tcb = ReadTcb(values);
    if (kind != KeyKind::kBezier) return shape;
    shape.in = ReadVector(values);
    shape.out = ReadVector(values);
    values.Int("flags");
    return shape;
}

// A position, rotation or scale controller inside *TM_ANIMATION; false for any other line.
bool AseParser::ReadKeyedChannel(AseTrack& track, const std::string& line) {
    if (const Controller* c = Opened(line, kPosition); c && OpensBlock(reader_, line, c->block)) {
        Restart(track.positionKind, c->kind, track.position, track.positionShape);
        ReadKeyLines(c->key, [&](int tick, ValueScanner& values) {
            track.position.push_back({tick, ReadVector(values)});
            track.positionShape.push_back(ReadShape(values, c->kind));
        });
        KeepKind(track.positionKind, track.position);
    } else if (const Controller* r = Opened(line, kRotation); r && OpensBlock(reader_, line, r->block)) {
        track.rotationKind = r->kind;
        track.rotation.clear();
        track.rotationTcb.clear();
        // Each key's axis and angle is the turn since the previous key, accumulated as the samples
        // are (ase_track.cpp); each key is kept on the previous one's side (q and -q are one rotation).
        glm::quat accumulated(1, 0, 0, 0);
        ReadKeyLines(r->key, [&](int tick, ValueScanner& values) {
            glm::quat next = glm::normalize(ReadAxisAngle(values) * accumulated);
            if (!track.rotation.empty() && glm::dot(next, accumulated) < 0) next = -next;
            accumulated = next;
            track.rotation.push_back({tick, accumulated});
            track.rotationTcb.push_back(r->kind == KeyKind::kTcb ? ReadTcb(values) : AseTcb{});
        });
        KeepKind(track.rotationKind, track.rotation);
    } else if (const Controller* k = Opened(line, kScale); k && OpensBlock(reader_, line, k->block)) {
        Restart(track.scaleKind, k->kind, track.scale, track.scaleShape);
        ReadKeyLines(k->key, [&](int tick, ValueScanner& values) {
            glm::vec3 factors = ReadVector(values);
            track.scale.push_back({tick, factors, ReadAxisAngle(values)});  // the axes are absolute
            track.scaleShape.push_back(ReadShape(values, k->kind));
        });
        KeepKind(track.scaleKind, track.scale);
    } else {
        return false;
    }
    return true;
}

// A float key's value (and a Bezier key's in and out tangents, then flags).
void AseParser::ReadFloatKey(AseFloatTrack& track, int tick, ValueScanner& values) {
    AseKeyShape<float> shape;
    float value = values.Float("value");
    if (track.kind == KeyKind::kBezier) {
        shape.in = values.Float("in");
        shape.out = values.Float("out");
        values.Int("flags");
    }
    if (track.kind == KeyKind::kTcb) shape.tcb = ReadTcb(values);
    track.keys.push_back({tick, value});
    track.shape.push_back(shape);
}

// A float track: call it after the line that opens its block (e.g. *NODE_VISIBILITY_TRACK {).
// It holds samples (*CONTROL_FLOAT_SAMPLE, bare or in *CONTROL_FLOAT_TRACK {}) or a float controller.
void AseParser::ReadFloatTrack(AseFloatTrack& track) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (const Controller* c = Opened(line, kFloat); c && OpensBlock(reader_, line, c->block)) {
            Restart(track.kind, c->kind, track.keys, track.shape);
            ReadKeyLines(c->key, [&](int tick, ValueScanner& values) { ReadFloatKey(track, tick, values); });
        } else if (KeyIs(line, "*CONTROL_FLOAT_SAMPLE") && track.kind == KeyKind::kSampled) {
            ValueScanner values(reader_, line);
            bool first = track.keys.empty();
            ReadFloatKey(track, ReadTick(values, first ? 0 : track.keys.back().tick, first), values);
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
    KeepKind(track.kind, track.keys);
}

}  // namespace ase

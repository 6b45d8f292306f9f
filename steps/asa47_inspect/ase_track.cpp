// ase_track.cpp - asa24 (section 2.3): a node's *TM_ANIMATION: position, rotation and scale
// samples, in Direct3D's axes.
#include "ase_parser.h"

#include <cstdio>

#include "common/error.h"
#include "inspect.h"

namespace ase {

// *TM_ANIMATION { *NODE_NAME "name"  *CONTROL_POS_TRACK {..}  *CONTROL_ROT_TRACK {..}  *CONTROL_SCALE_TRACK {..} }
AseTrack AseParser::ReadTmAnimation(std::string& name) {
    AseTrack track;
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (KeyIs(line, "*NODE_NAME")) name = ValueScanner(reader_, line).Quoted("node name");
        else if (OpensBlock(reader_, line, "*CONTROL_POS_TRACK")) ReadPositionTrack(track.position);
        else if (OpensBlock(reader_, line, "*CONTROL_ROT_TRACK")) ReadRotationTrack(track.rotation);
        else if (OpensBlock(reader_, line, "*CONTROL_SCALE_TRACK")) ReadScaleTrack(track.scale);
        else if (ReadKeyedChannel(track, line)) continue;  // asa42 (section 4.2): linear and Bezier keys; asa43: TCB
        else if (!line.empty() && line.back() == '{' && KeyOf(line).substr(0, 9) == "*CONTROL_") {
            // asa43: any other controller (Max's noise, expression, list, ...) is not read.
            Warn(reader_.Path(), reader_.Line(), std::string(KeyOf(line)) + " is not read (sampled, linear, Bezier and TCB tracks are); \"" +
                                                     name + "\" keeps the static value for it");
            SkipBlockIfOpened(reader_, line);
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
    return track;
}

// Every sample line starts with its tick, and the ticks must not go back.
int AseParser::ReadTick(ValueScanner& values, int previous, bool first) {
    int tick = values.Int("tick");
    if (!first && tick < previous)
        reader_.Fail("tick " + std::to_string(tick) + " comes before the previous sample's tick " + std::to_string(previous));
    return tick;
}

// Max's x, y, z as Direct3D's x, z, y, like the vertices (asa05, section 1.4).
glm::vec3 AseParser::ReadVector(ValueScanner& values) {
    float x = values.Float("x"), y = values.Float("y"), z = values.Float("z");
    return glm::vec3(x, z, y);
}

// An axis and angle as a quaternion. In Max's axes the rotation is
// angleAxis(-angle, axis) (Max's angle is left-handed); the y/z swap reverses it
// once more, so in Direct3D's axes it is angleAxis(angle, (x, z, y)). A zero
// axis (Max writes 0 0 0 0 for "no change") is no rotation.
glm::quat AseParser::ReadAxisAngle(ValueScanner& values) {
    glm::vec3 axis = ReadVector(values);
    float angle = values.Float("angle");
    if (glm::length(axis) < 1e-6f) return glm::quat(1, 0, 0, 0);
    return glm::angleAxis(angle, glm::normalize(axis));
}

// *CONTROL_POS_SAMPLE tick x y z: where the node is in its parent at that tick.
void AseParser::ReadPositionTrack(std::vector<AsePosKey>& keys) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, "*CONTROL_POS_SAMPLE")) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        int tick = ReadTick(values, keys.empty() ? 0 : keys.back().tick, keys.empty());
        keys.push_back({tick, ReadVector(values)});
    }
}

// *CONTROL_ROT_SAMPLE tick ax ay az angle: the rotation since the previous sample.
// As the lesson does, each delta is turned into a quaternion and accumulated
// from identity: "previous, then delta" (D3DXQuaternionMultiply(&r, &prev, &delta)),
// which with GLM's column vectors is delta * previous.
void AseParser::ReadRotationTrack(std::vector<AseRotKey>& keys) {
    int depth = reader_.Depth();
    std::string line;
    glm::quat accumulated(1, 0, 0, 0);
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, "*CONTROL_ROT_SAMPLE")) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        int tick = ReadTick(values, keys.empty() ? 0 : keys.back().tick, keys.empty());
        accumulated = glm::normalize(ReadAxisAngle(values) * accumulated);
        keys.push_back({tick, accumulated});
    }
}

// *CONTROL_SCALE_SAMPLE tick sx sy sz ax ay az angle: scale factors along the
// axes the axis and angle turn to (most exports write 0 0 0 0: the node's own).
void AseParser::ReadScaleTrack(std::vector<AseScaleKey>& keys) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, "*CONTROL_SCALE_SAMPLE")) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        int tick = ReadTick(values, keys.empty() ? 0 : keys.back().tick, keys.empty());
        glm::vec3 scale = ReadVector(values);
        keys.push_back({tick, scale, ReadAxisAngle(values)});
    }
}

// --print-tracks: per animated node, what each track holds; the last rotation as
// an axis and angle (in Direct3D's axes, right-handed radians as GLM gives them).
namespace {

template <class Keys>
void PrintTrack(const char* what, const Keys& keys, KeyKind kind) {
    if (keys.empty()) {
        std::printf("    %-8s none\n", what);
        return;
    }
    if (kind != KeyKind::kSampled) {  // asa42: a key-framed channel's kind and key count
        const char* name = kind == KeyKind::kLinear ? "linear" : kind == KeyKind::kBezier ? "Bezier" : "TCB";
        std::printf("    %-8s %5zu %s key%s, ticks %d to %d\n", what, keys.size(), name, keys.size() == 1 ? "" : "s",
                    keys.front().tick, keys.back().tick);
        return;
    }
    std::printf("    %-8s %5zu sample%s, ticks %d to %d\n", what, keys.size(), keys.size() == 1 ? " " : "s",
                keys.front().tick, keys.back().tick);
}

}  // namespace

void PrintTracks(const AseFile& file) {
    for (const AseNode& node : file.nodes) {
        if (node.track.Empty()) continue;
        std::printf("%s\n", node.name.c_str());
        PrintTrack("position", node.track.position, node.track.positionKind);
        PrintTrack("rotation", node.track.rotation, node.track.rotationKind);
        PrintTrack("scale", node.track.scale, node.track.scaleKind);
        if (!node.track.rotation.empty()) {
            glm::quat last = node.track.rotation.back().rotation;
            glm::vec3 axis = glm::normalize(glm::axis(last));  // glm::axis loses length for tiny angles
            std::printf("    last rotation %.4f rad about (%.4f, %.4f, %.4f)\n", glm::angle(last), axis.x, axis.y, axis.z);
        }
    }
}

}  // namespace ase

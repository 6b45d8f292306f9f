// animation.h - asa25 and asa26 (sections 2.4 and 2.5): hierarchical animation, interpolated.
//
// At a tick, each node's local matrix is built from its tracks, scale first, then
// rotation, then translation (the lesson's S * R * T with row vectors, T * R * S
// with GLM's column vectors). asa26 (section 2.5): between two samples, positions and
// scales are interpolated linearly and rotations by quaternion slerp along the
// shorter arc; after the last sample it holds. A component without a track, or
// before its track's first sample, keeps the static local matrix's value. Then,
// parents first, world = parent's world * local.
#pragma once

#include <cstdio>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "ase_data.h"

namespace ase {

// A local matrix taken apart. A mirror (negative determinant) is a negative scale
// on all three axes: the exporter never writes the mirror's sign, so the tracks'
// scale takes it from here.
struct LocalParts {
    glm::vec3 position{0.0f};
    glm::quat rotation{1, 0, 0, 0};
    glm::vec3 scale{1.0f};
    // asa26 (section 2.5): each track's sampling step in ticks (its shortest gap), worked
    // out once: a longer gap is a held value.
    int positionStep = 1, rotationStep = 1, scaleStep = 1;
};
LocalParts RestOf(const AseNode& node);  // its static local matrix taken apart

// The node's local matrix at `tick`.
glm::mat4 LocalAt(const AseNode& node, const LocalParts& rest, double tick);

// asa42 (section 4.2): a float track's value at `tick` (*NODE_VISIBILITY_TRACK's).
float FloatAt(const AseFloatTrack& track, double tick);

// Every node's world matrix at a tick. Nodes come parents first (asa22, section 2.1), so
// one pass in file order is enough: no search by name, linear in the node count.
class Animator {
public:
    explicit Animator(const AseFile& file);  // takes the static local matrices apart, once
    void Evaluate(const AseFile& file, double tick);
    const std::vector<glm::mat4>& Worlds() const { return worlds_; }
    // asa36 (section 3.6): the same into a pose of someone else's (an instance's): one
    // matrix a node at `worlds`. The animator itself does not change, so instances share it.
    void EvaluateInto(const AseFile& file, double tick, glm::mat4* worlds) const;

private:
    std::vector<LocalParts> rest_;
    std::vector<glm::mat4> worlds_;
};

// --check: the two oracles of an ASE file. At the first frame, the local matrix
// from the tracks must equal inverse(parent's NODE_TM) * NODE_TM, and the local
// vertices moved by the animated world matrices must land on the file's
// *MESH_VERTEX values. Prints a line for each node that is off, then
// "max-error LOCAL VERTEX" (positions relative to the model's size).
// Returns 0 when all are within 2e-3, else 1.
int CheckAgainstFile(const AseFile& file, std::FILE* out);

// --print-world FRAME: "NAME<TAB>16 floats" a node: its world matrix at FRAME,
// in Direct3D's axes, in GLM's column-major order.
void PrintWorlds(const AseFile& file, double frame, std::FILE* out);

}  // namespace ase

// ase_hierarchy.cpp - asa22 (section 2.1): every object is a node; parents by name, local
// matrices, and the vertices moved into their node's local space.
#include "ase_parser.h"

#include <cmath>
#include <unordered_map>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "common/error.h"

namespace ase {

bool AseParser::IsOtherNode(const std::string& line) {
    return KeyIs(line, "*HELPEROBJECT") || KeyIs(line, "*CAMERAOBJECT") || KeyIs(line, "*LIGHTOBJECT") ||
           KeyIs(line, "*SHAPEOBJECT");
}

int AseParser::NewNode(AseFile& file, std::string kind) {
    file.nodes.emplace_back();
    file.nodes.back().kind = std::move(kind);
    file.nodes.back().line = reader_.Line();
    return int(file.nodes.size()) - 1;
}

// The lines every node kind has: *NODE_NAME, *NODE_PARENT, *NODE_TM. A second
// *NODE_TM (cameras, lights) is the target's: a node of its own. True if handled.
bool AseParser::ReadNodeLine(AseFile& file, int node, int& nodeTms, const std::string& line) {
    if (KeyIs(line, "*NODE_NAME")) {
        file.nodes[size_t(node)].name = ValueScanner(reader_, line).Quoted("node name");
    } else if (KeyIs(line, "*NODE_PARENT")) {
        file.nodes[size_t(node)].parentName = ValueScanner(reader_, line).Quoted("parent name");
    } else if (OpensBlock(reader_, line, "*NODE_TM") && nodeTms++ == 0) {
        file.nodes[size_t(node)].tmWorld = ReadNodeTm(nullptr);
    } else if (OpensBlock(reader_, line, "*NODE_TM")) {
        int target = NewNode(file, "TARGET");
        std::string name = file.nodes[size_t(node)].name + ".Target";
        file.nodes[size_t(target)].tmWorld = ReadNodeTm(&name);
        file.nodes[size_t(target)].name = name;
    } else if (OpensBlock(reader_, line, "*TM_ANIMATION")) {
        // asa24 (section 2.3): the block names its node: the object's, or (the second
        // block of a camera or light) its target's, the node made last.
        std::string name;
        AseTrack track = ReadTmAnimation(name);
        AseNode& last = file.nodes.back();
        (last.kind == "TARGET" && name == last.name ? last : file.nodes[size_t(node)]).track = std::move(track);
    } else if (OpensBlock(reader_, line, "*NODE_VISIBILITY_TRACK")) {  // asa44: ase_visibility.cpp
        ReadFloatTrack(file.nodes[size_t(node)].visibility);
    } else if (KeyIs(line, "*CONTROL_POS_TRACK") || KeyIs(line, "*CONTROL_ROT_TRACK") ||
               KeyIs(line, "*CONTROL_SCALE_TRACK")) {
        reader_.Fail(std::string(KeyOf(line)) + " outside a *TM_ANIMATION block");
    } else {
        return false;
    }
    return true;
}

// *HELPEROBJECT, *CAMERAOBJECT, ...: a node without a mesh.
void AseParser::ReadOtherNode(AseFile& file, std::string kind) {
    int node = NewNode(file, std::move(kind)), nodeTms = 0, depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line))
        if (!ReadNodeLine(file, node, nodeTms, line) && !ReadLightLine(file, node, line) &&  // asa35: ase_light.cpp
            !ReadCameraLine(file, node, line))                                                 // asa46: ase_camera.cpp
            SkipBlockIfOpened(reader_, line);
    FinishCamera(file, node);
}

// *NODE_PARENT names the parent. Nodes are written parents first, so the
// parent is the nearest node of that name written BEFORE this one (names can
// repeat). A parent that is not there (a partial export, a node naming itself
// or a later node) leaves the node at the root, with a warning. Looking only
// backwards also means the hierarchy can have no cycle.
void AseParser::ResolveParents(AseFile& file) {
    std::unordered_map<std::string, int> latest;  // name -> the last node of that name so far
    for (size_t i = 0; i < file.nodes.size(); ++i) {
        AseNode& node = file.nodes[i];
        if (!node.parentName.empty()) {
            auto found = latest.find(node.parentName);
            if (found != latest.end()) {
                node.parent = found->second;
            } else {
                Warn(reader_.Path(), node.line, "*NODE_PARENT \"" + node.parentName + "\" of \"" + node.name +
                     "\" is no node written before it; \"" + node.name + "\" stays at the root");
            }
        }
        latest[node.name] = int(i);
    }
}

// asa41 (section 4.1): Blender 2.53's script writes a zero *TM_ROW2 for a flat object. Its
// vertices are all in the file (in world space, on the node's plane): give the flat axis unit
// length, at right angles to the other two, so that the matrix can be inverted; the vertices
// then have 0 along it, and the node keeps its place, its turn and its other two axes.
// An axis that cannot be rebuilt so (two zero axes, or the node a point) leaves only the position.
namespace {
glm::mat4 Invertible(glm::mat4 tm) {
    for (int i = 0; i < 3; ++i) {
        glm::vec3 normal = glm::cross(glm::vec3(tm[(i + 1) % 3]), glm::vec3(tm[(i + 2) % 3]));
        if (glm::length(glm::vec3(tm[i])) < 1e-6f && glm::length(normal) > 1e-12f && std::isfinite(glm::length(normal)))
            tm[i] = glm::vec4(glm::normalize(normal), 0.0f);
    }
    if (std::abs(glm::determinant(tm)) < 1e-12f) return glm::translate(glm::mat4(1.0f), glm::vec3(tm[3]));
    return tm;
}
}  // namespace

// local = inverse(parent's world) * world; the vertices, which Max wrote in
// world space, move into their node's local space: v_local = inverse(world) * v_world.
void AseParser::ToLocalSpace(AseFile& file) {
    for (AseNode& node : file.nodes) {
        if (std::abs(glm::determinant(node.tmWorld)) < 1e-12f) {  // asa41: was an error
            Warn(reader_.Path(), node.line, "the *NODE_TM of \"" + node.name + "\" cannot be inverted (a zero scale?); " +
                                                "its flat axis is taken as unit length");
            node.tmWorld = Invertible(node.tmWorld);
        }
        glm::mat4 parentWorld = node.parent >= 0 ? file.nodes[size_t(node.parent)].tmWorld : glm::mat4(1.0f);
        node.tmLocal = glm::inverse(parentWorld) * node.tmWorld;
    }
    for (AseMesh& mesh : file.geometries) {
        mesh.worldVertices = mesh.vertices;
        const AseNode& node = file.nodes[size_t(mesh.node)];
        glm::mat4 toLocal = glm::inverse(node.tmWorld);
        for (AseVertex& v : mesh.vertices) {
            glm::vec4 local = toLocal * glm::vec4(v.x, v.y, v.z, 1.0f);
            // An invertible matrix can still have an inverse whose products leave the float range.
            if (!std::isfinite(local.x) || !std::isfinite(local.y) || !std::isfinite(local.z))
                throw InputError(reader_.Path(), node.line, "the *NODE_TM of \"" + node.name +
                                                                "\" takes a vertex beyond the float range to local space");
            v = AseVertex{local.x, local.y, local.z};
        }
    }
}


}  // namespace ase

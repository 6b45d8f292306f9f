// normals.cpp - asa33 (section 3.3): the normals to shade with, and the lit render arrays;
// asa34 (section 3.4): normals from smoothing groups.
#include "normals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "inspect.h"

namespace ase {

namespace {
glm::vec3 Position(const AseMesh& mesh, int v) {
    const AseVertex& p = mesh.vertices[std::size_t(v)];
    return glm::vec3(p.x, p.y, p.z);
}

// The corners of face i as stored (a, b, c): vertex indices.
std::array<int, 3> Corners(const AseFace& f) { return {f.a, f.b, f.c}; }

// The face's angle at corner k, in radians.
float CornerAngle(const AseMesh& mesh, std::size_t face, int k) {
    std::array<int, 3> c = Corners(mesh.faces[face]);
    glm::vec3 p = Position(mesh, c[std::size_t(k)]);
    glm::vec3 e1 = Position(mesh, c[std::size_t((k + 1) % 3)]) - p, e2 = Position(mesh, c[std::size_t((k + 2) % 3)]) - p;
    float l1 = glm::length(e1), l2 = glm::length(e2);
    if (l1 <= 0 || l2 <= 0) return 0;
    return std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0f, 1.0f));
}

double AngleDegrees(glm::vec3 a, glm::vec3 b) {
    float la = glm::length(a), lb = glm::length(b);
    if (la <= 0 || lb <= 0) return 180.0;
    return glm::degrees(std::acos(std::clamp(double(glm::dot(a, b)) / (double(la) * lb), -1.0, 1.0)));
}
}  // namespace

glm::vec3 FaceNormal(const AseMesh& mesh, std::size_t face) {
    const AseFace& f = mesh.faces[face];
    // Stored a, b, c are the file's A, C, B in x, z, y: this cross product is Max's outward
    // (B - A) x (C - A), read x, z, y like a normal of the file.
    glm::vec3 n = glm::cross(Position(mesh, f.b) - Position(mesh, f.a), Position(mesh, f.c) - Position(mesh, f.a));
    float length = glm::length(n);
    return length > 0 ? n / length : glm::vec3(0, 1, 0);
}

std::vector<glm::vec3> SmoothingNormals(const AseMesh& mesh) {
    std::size_t count = mesh.faces.size();
    std::vector<glm::vec3> faceNormals(count);
    for (std::size_t i = 0; i < count; ++i) faceNormals[i] = FaceNormal(mesh, i);
    // The faces around each vertex, with their angle there: one array of every corner, sorted
    // by vertex (vertex v's are around[first[v]] to around[first[v + 1]]), in face order.
    std::vector<std::size_t> first(mesh.vertices.size() + 1, 0);
    for (const AseFace& f : mesh.faces)
        for (int v : Corners(f)) ++first[std::size_t(v) + 1];
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) first[v + 1] += first[v];
    std::vector<std::pair<std::size_t, float>> around(count * 3);
    std::vector<std::size_t> next(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
        std::array<int, 3> c = Corners(mesh.faces[i]);
        for (int k = 0; k < 3; ++k) around[next[std::size_t(c[std::size_t(k)])]++] = {i, CornerAngle(mesh, i, k)};
    }
    std::vector<glm::vec3> normals(count * 3);
    for (std::size_t i = 0; i < count; ++i) {
        unsigned groups = mesh.faceSmoothing.empty() ? 0 : mesh.faceSmoothing[i];
        std::array<int, 3> c = Corners(mesh.faces[i]);
        for (int k = 0; k < 3; ++k) {
            glm::vec3 sum(0.0f);
            if (groups != 0) {
                std::size_t v = std::size_t(c[std::size_t(k)]);
                for (std::size_t a = first[v]; a < first[v + 1]; ++a)
                    if (mesh.faceSmoothing[around[a].first] & groups) sum += around[a].second * faceNormals[around[a].first];
            }
            float length = glm::length(sum);
            normals[i * 3 + std::size_t(k)] = length > 1e-12f ? sum / length : faceNormals[i];
        }
    }
    return normals;
}

std::vector<glm::vec3> CornerNormals(const AseMesh& mesh) {
    if (mesh.cornerNormals.size() == mesh.faces.size() * 3 && !mesh.faces.empty()) {
        std::vector<glm::vec3> normals = mesh.cornerNormals;
        for (std::size_t i = 0; i < normals.size(); ++i) {
            float length = glm::length(normals[i]);
            normals[i] = length > 0 ? normals[i] / length : FaceNormal(mesh, i / 3);
        }
        return normals;
    }
    return SmoothingNormals(mesh);
}

NormalAgreement CompareNormals(const AseMesh& mesh) {
    NormalAgreement result;
    if (mesh.cornerNormals.size() != mesh.faces.size() * 3) return result;
    std::vector<glm::vec3> computed = SmoothingNormals(mesh);
    double sum = 0;
    for (std::size_t i = 0; i < computed.size(); ++i) {
        double angle = AngleDegrees(mesh.cornerNormals[i], computed[i]);
        if (mesh.faceSmoothing.size() == mesh.faces.size() && mesh.faceSmoothing[i / 3] != 0) {
            ++result.corners;
            sum += angle;
            result.largest = std::max(result.largest, angle);
        } else {
            ++result.flatCorners;
            result.largestFlat = std::max(result.largestFlat, angle);
        }
    }
    if (result.corners > 0) result.mean = sum / double(result.corners);
    return result;
}

void BuildLitArrays(const AseMesh& mesh, const std::vector<glm::vec3>& normals, std::vector<RenderVertex>& vertices,
                    std::vector<std::uint32_t>& indices) {
    // A corner's render vertex is one for its position, texture vertex, colour and normal (its
    // bits): the render vertices made so far are chained by position (head: the latest one at
    // each vertex, then `next`), so a corner looks only at those of its own position.
    constexpr std::uint32_t kNone = 0xffffffffu;
    struct Made {
        int t, c;
        std::uint32_t normal[3];
        std::uint32_t next;  // the one made before it at the same position, or kNone
    };
    std::vector<std::uint32_t> head(mesh.vertices.size(), kNone);
    std::vector<Made> made;
    made.reserve(mesh.vertices.size());
    vertices.reserve(vertices.size() + mesh.vertices.size());
    const std::uint32_t base = std::uint32_t(vertices.size());
    auto bits = [](float f) {
        std::uint32_t b;
        std::memcpy(&b, &f, sizeof b);
        return b;
    };
    bool textured = !mesh.tfaces.empty(), colored = !mesh.cfaces.empty();
    for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
        std::array<int, 3> p = Corners(mesh.faces[i]);
        std::array<int, 3> t = textured ? Corners(mesh.tfaces[i]) : std::array<int, 3>{-1, -1, -1};
        std::array<int, 3> c = colored ? Corners(mesh.cfaces[i]) : std::array<int, 3>{-1, -1, -1};
        for (std::size_t k = 0; k < 3; ++k) {
            glm::vec3 n = normals[i * 3 + k];
            const std::uint32_t nb[3] = {bits(n.x), bits(n.y), bits(n.z)};
            std::uint32_t& first = head[std::size_t(p[k])];
            std::uint32_t found = first;
            while (found != kNone && !(made[found].t == t[k] && made[found].c == c[k] &&
                                       std::memcmp(made[found].normal, nb, sizeof nb) == 0))
                found = made[found].next;
            if (found == kNone) {
                found = std::uint32_t(made.size());
                made.push_back({t[k], c[k], {nb[0], nb[1], nb[2]}, first});
                first = found;
                RenderVertex r{Position(mesh, p[k])};
                if (t[k] >= 0) r.uv = glm::vec2(mesh.tvertices[std::size_t(t[k])].u, mesh.tvertices[std::size_t(t[k])].v);
                if (c[k] >= 0) {
                    const AseVertex& col = mesh.cvertices[std::size_t(c[k])];
                    r.color = glm::vec3(col.x, col.y, col.z);
                }
                r.normal = n;
                vertices.push_back(r);
            }
            indices.push_back(base + found);
        }
    }
}

// asa34 --compare-normals: the file's corner normals against those of the smoothing groups,
// per geometry and over the file; exit 1 when the largest angle inside a group is 1 degree or more.
int CompareNormals(const AseFile& file) {
    double largest = 0, largestFlat = 0;
    size_t corners = 0, withNormals = 0;
    for (const AseMesh& mesh : file.geometries) {
        NormalAgreement a = CompareNormals(mesh);
        if (a.corners + a.flatCorners == 0) continue;
        ++withNormals;
        std::printf("  %-24s %6zu corners in a group: largest %7.3f deg, mean %6.3f deg; %5zu flat corners: largest %7.3f deg\n",
                    mesh.nodeName.c_str(), a.corners, a.largest, a.mean, a.flatCorners, a.largestFlat);
        largest = std::max(largest, a.largest);
        largestFlat = std::max(largestFlat, a.largestFlat);
        corners += a.corners;
    }
    std::printf("%zu of %zu geometries have *MESH_NORMALS; %zu corners in a smoothing group: largest angle %.3f deg "
                "(flat faces: %.3f deg)\n",
                withNormals, file.geometries.size(), corners, largest, largestFlat);
    return largest < 1.0 ? 0 : 1;
}

}  // namespace ase
